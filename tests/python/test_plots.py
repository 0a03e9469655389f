"""bench/plots.py on the committed results (bench/results): every table and figure is written,
the tables are the committed ones, the SVGs are XML with their axis titles and are the same
bytes on a rerun, the views-at-scale rows draw view_time_vs_n.svg and only that, and bad input
is one line on stderr, exit status 2 and no file written."""
import json
import pathlib
import subprocess
import sys
import xml.etree.ElementTree as ET

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
SCRIPT = ROOT / "bench" / "plots.py"
RESULTS = ROOT / "bench" / "results"
INPUTS = ["--bench", RESULTS / "lanecast_bench.json", "--scale", RESULTS / "scale_bench.json",
          "--errors", RESULTS / "error_vs_time.csv"]
TABLES = ["render_table.md", "scale_table.md"]
# Each figure's axis titles, as the SVG's text carries them.
AXIS_TITLES = {
    "performance.svg": ["ns per ray (log scale); lower is faster", "ns per ray (log scale)",
                        "spheres in the scene (log scale)"],
    "scale.svg": ["ns per ray (log scale)", "spheres N (log scale)"],
    "error_vs_time.svg": ["ns per ray–object test (median)", "scale-normalized t error (u)"],
}


@pytest.fixture(scope="module", autouse=True)
def matplotlib_installed():
    """Skips every test where matplotlib is missing. A fixture, not a module-level skip, so the
    tests are still collected: pytest exits 0 with them skipped instead of 5 (nothing collected)."""
    pytest.importorskip("matplotlib")


def run(out_dir, *args):
    return subprocess.run([sys.executable, str(SCRIPT), *map(str, args), "--out", str(out_dir)],
                          capture_output=True, text=True)


@pytest.fixture(scope="module")
def generated(tmp_path_factory):
    out = tmp_path_factory.mktemp("plots")
    done = run(out, *INPUTS)
    assert done.returncode == 0, done.stderr
    return out


def test_every_table_and_figure_is_written(generated):
    assert sorted(p.name for p in generated.iterdir()) == sorted(TABLES + list(AXIS_TITLES))


@pytest.mark.parametrize("name", TABLES)
def test_tables_are_the_committed_ones(generated, name):
    assert (generated / name).read_text(encoding="utf-8") == (RESULTS / name).read_text(encoding="utf-8")


@pytest.mark.parametrize("name", sorted(AXIS_TITLES))
def test_figure_is_svg_with_its_axis_titles(generated, name):
    root = ET.parse(generated / name).getroot()
    assert root.tag == "{http://www.w3.org/2000/svg}svg"
    text = {t.strip() for t in root.itertext() if t.strip()}
    for title in AXIS_TITLES[name]:
        assert title in text, f"{name} has no axis title {title!r}"


def test_rerun_gives_the_same_bytes(generated, tmp_path):
    done = run(tmp_path, *INPUTS)
    assert done.returncode == 0, done.stderr
    for name in AXIS_TITLES:
        assert (tmp_path / name).read_bytes() == (generated / name).read_bytes(), name


def view_rows():
    """Rows as view_benchmarks.cpp names them: every n, view and engine at two sizes."""
    rows = []
    for n in (100000, 1000000):
        for view in ("orthographic", "pinhole-outside", "pinhole-inside"):
            for engine, ms in (("kernel", 1e-5 * n), ("embree", 3e-5 * n)):
                for size in ("400x400", "1920x1080"):
                    name = f"render/random-{n}/{view}/{engine}/float/{size}/min_time:0.100"
                    rows.append({"name": name, "run_name": name, "run_type": "iteration", "iterations": 5,
                                 "real_time": ms, "cpu_time": ms, "time_unit": "ms", "rays/s": 1.6e5 / ms})
    return rows


def test_view_rows_draw_view_time_vs_n_and_stay_out_of_the_render_table(tmp_path):
    doc = json.loads((RESULTS / "lanecast_bench.json").read_text(encoding="utf-8"))
    doc["benchmarks"] += view_rows()
    bench = tmp_path / "with_views.json"
    bench.write_text(json.dumps(doc), encoding="utf-8")
    out = tmp_path / "out"
    out.mkdir()
    done = run(out, "--bench", bench)
    assert done.returncode == 0, done.stderr
    assert sorted(p.name for p in out.iterdir()) == ["performance.svg", "render_table.md", "view_time_vs_n.svg"]
    table = (out / "render_table.md").read_text(encoding="utf-8")
    assert table == (RESULTS / "render_table.md").read_text(encoding="utf-8")
    text = {t.strip() for t in ET.parse(out / "view_time_vs_n.svg").getroot().itertext() if t.strip()}
    for title in ["ms per frame (log scale)", "spheres N (log scale)", "400×400", "1920×1080",
                  "pinhole-inside, Embree 3", "orthographic, lanecast"]:
        assert title in text, f"view_time_vs_n.svg has no text {title!r}"


def test_only_view_rows_write_only_view_time_vs_n(tmp_path):
    bench = tmp_path / "views.json"
    bench.write_text(json.dumps({"benchmarks": view_rows()}), encoding="utf-8")
    done = run(tmp_path / ".", "--bench", bench)
    assert done.returncode == 0, done.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["view_time_vs_n.svg", "views.json"]


def without_column(path, column, tmp_path):
    """A copy of the CSV at path without `column`."""
    lines = [line.split(",") for line in path.read_text(encoding="utf-8").splitlines()]
    keep = [i for i, head in enumerate(lines[0]) if head != column]
    out = tmp_path / "no_column.csv"
    out.write_text("\n".join(",".join(row[i] for i in keep) for row in lines) + "\n", encoding="utf-8")
    return out


def bad_input(kind, tmp_path):
    """(arguments with one bad input among good ones, the bad file's path)."""
    if kind == "missing file":
        bad = tmp_path / "absent.json"
        return ["--bench", bad, "--errors", RESULTS / "error_vs_time.csv"], bad
    if kind == "not benchmark JSON":
        bad = tmp_path / "other.json"
        bad.write_text('{"rows": []}', encoding="utf-8")
        return ["--bench", RESULTS / "lanecast_bench.json", "--scale", bad], bad
    bad = without_column(RESULTS / "error_vs_time.csv", "p99", tmp_path)
    return ["--bench", RESULTS / "lanecast_bench.json", "--errors", bad], bad


@pytest.mark.parametrize("kind", ["missing file", "not benchmark JSON", "missing CSV column"])
def test_bad_input_is_one_line_and_writes_nothing(kind, tmp_path):
    args, bad = bad_input(kind, tmp_path)
    out = tmp_path / "out"
    out.mkdir()
    done = run(out, *args)
    assert done.returncode == 2, done.stderr
    lines = done.stderr.splitlines()
    assert len(lines) == 1 and str(bad) in lines[0], done.stderr
    assert list(out.iterdir()) == []
