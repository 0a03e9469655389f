"""The stubs python/lanecast/__init__.pyi held to the compiled module (docs/design.md §16), where
mypy's stubtest cannot look: pybind11 functions have no inspect.signature, only the signature line
that heads each docstring. mismatches() reads both and lists every difference."""
import ast
import inspect

# Dunders that are part of the API: the stub declares them exactly when the module has them.
API_DUNDERS = {"__init__", "__len__", "__getstate__", "__setstate__"}


def _has_signature(obj):
    """Whether obj's docstring starts with pybind11's signature line (a wrapper of a slot such as
    object.__init__, which a class without a constructor keeps, does not)."""
    return ") -> " in (getattr(obj, "__doc__", None) or "").split("\n")[0]


def _doc_body(doc):
    """A pybind11 docstring without its leading signature line, cleaned like ast.get_docstring."""
    lines = (doc or "").split("\n")
    if ") -> " in lines[0]:
        lines = lines[1:]
    return inspect.cleandoc("\n".join(lines))


def _params(function):
    """[(name, keyword_only, default or ...)] of an ast.FunctionDef; defaults as literals."""
    a = function.args
    positional = a.posonlyargs + a.args
    defaults = [...] * (len(positional) - len(a.defaults)) + [ast.literal_eval(d) for d in a.defaults]
    keyword = [ast.literal_eval(d) if d is not None else ... for d in a.kw_defaults]
    return ([(p.arg, False, d) for p, d in zip(positional, defaults)] +
            [(p.arg, True, d) for p, d in zip(a.kwonlyargs, keyword)])


def _runtime_params(obj):
    """The parameters of pybind11's signature line `name(a: T, b: T = x, *, c: T = y) -> R`."""
    line = obj.__doc__.split("\n")[0]
    return _params(ast.parse(f"def {line}: ...").body[0])


def _is_overload(function):
    return any(isinstance(d, ast.Name) and d.id == "overload" for d in function.decorator_list)


def _compare_function(where, obj, defs, out):
    """defs: the stub's defs of one name (several when overloaded). Each has the runtime's
    parameter names in order, keyword-only where they are (an overload may narrow a positional
    one to keyword-only); a plain def has the runtime's defaults, an overload those it gives;
    the first def carries the docstring."""
    if isinstance(obj, property):
        runtime, doc = None, obj.__doc__
    else:
        runtime, doc = _runtime_params(obj), obj.__doc__
    for function in defs:
        if runtime is None:
            continue
        stub, overload = _params(function), _is_overload(function)
        if [n for n, _, _ in stub] != [n for n, _, _ in runtime]:
            out.append(f"{where}: stub parameters {[n for n, _, _ in stub]} != module's {[n for n, _, _ in runtime]}")
            continue
        for (name, keyword, want), (_, stub_keyword, got) in zip(runtime, stub):
            if keyword != stub_keyword and (keyword or not overload):
                out.append(f"{where}: {name} is {'not ' * keyword}keyword-only in the stub")
            if got is not ... and (got != want or type(got) is not type(want)):
                out.append(f"{where}: default of {name} is {got!r} in the stub, {want!r} in the module")
            if got is ... and want is not ... and not overload:
                out.append(f"{where}: {name} has no default in the stub, {want!r} in the module")
    stub_doc = ast.get_docstring(defs[0]) or ""
    if stub_doc != _doc_body(doc):
        out.append(f"{where}: the stub's docstring differs from the module's")


def _compare_members(where, runtime_names, stub_body, get, out):
    """Compares the public names of a module or class and each function's signature."""
    defs, values = {}, set()
    for node in stub_body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            defs.setdefault(node.name, []).append(node)
        elif isinstance(node, ast.AnnAssign):
            values.add(node.target.id)
    stub_names = {n for n in set(defs) | values if not n.startswith("_") or n in API_DUNDERS}
    for name in sorted(runtime_names - stub_names):
        out.append(f"{where}{name}: in the module, not in the stub")
    for name in sorted(stub_names - runtime_names):
        out.append(f"{where}{name}: in the stub, not in the module")
    for name in sorted(runtime_names & set(defs)):
        obj, nodes = get(name), defs[name]
        if isinstance(nodes[0], ast.ClassDef):
            _compare_class(f"{where}{name}", obj, nodes[0], out)
        else:
            _compare_function(f"{where}{name}", obj, nodes, out)


def _compare_class(where, cls, node, out):
    if (ast.get_docstring(node) or "") != inspect.cleandoc(cls.__doc__ or ""):
        out.append(f"{where}: the stub's docstring differs from the module's")
    names = {n for n, obj in vars(cls).items()
             if not n.startswith("_") or (n in API_DUNDERS and _has_signature(obj))}
    _compare_members(f"{where}.", names, node.body, lambda n: vars(cls)[n], out)


def mismatches(module, stub_path):
    """Every difference between the compiled module and its stub file, as readable lines."""
    tree = ast.parse(stub_path.read_text())
    out = []
    names = {n for n in dir(module) if not n.startswith("_")}
    _compare_members("lanecast.", names, tree.body, lambda n: getattr(module, n), out)
    return out
