#include "cli_run.hpp"

#include <algorithm>
#include <cstdlib>
#include <sstream>

#include <sys/wait.h>

namespace lanecast::testing {

RunResult CliTest::run(const std::string& args, const std::string& prefix) const {
    const std::string out = capture_.file("stdout");
    const std::string err = capture_.file("stderr");
    const std::string command = "cd '" + dir.path().string() + "' && " + prefix + " '" LANECAST_EXE "' " + args + " >'" +
                                out + "' 2>'" + err + "'";
    const int raw = std::system(command.c_str());
    RunResult r;
    r.status = (raw != -1 && WIFEXITED(raw)) ? WEXITSTATUS(raw) : -1;
    r.out = read_file(out);
    r.err = read_file(err);
    return r;
}

RunResult CliTest::run_piped(const std::string& args, const std::string& reader, const std::string& prefix) const {
    const std::string out = capture_.file("stdout");
    const std::string err = capture_.file("stderr");
    const std::string status = capture_.file("status");
    // The subshell reports the tool's status: the pipeline's would be the reader's.
    const std::string command = "cd '" + dir.path().string() + "' && ( " + prefix + " '" LANECAST_EXE "' " + args +
                                " 2>'" + err + "'; echo $? >'" + status + "' ) | " + reader + " >'" + out + "'";
    const int raw = std::system(command.c_str());
    RunResult r;
    const std::string code = read_file(status);
    r.status = (raw != -1 && WIFEXITED(raw) && !code.empty()) ? std::stoi(code) : -1;
    r.out = read_file(out);
    r.err = read_file(err);
    return r;
}

void CliTest::keep(const std::string& name, const std::string& contents) {
    dir.write(name, contents);
    kept_[name] = contents;
}

void CliTest::expect_kept(const std::vector<std::string>& others) const {
    std::vector<std::string> names = others;
    for (const auto& [name, contents] : kept_) {
        names.push_back(name);
        EXPECT_TRUE(read_file(dir.file(name)) == contents) << name << " was changed";
    }
    std::sort(names.begin(), names.end());
    EXPECT_EQ(dir.entries(), names) << "files left in the directory";
}

std::vector<std::string> CliTest::lines(const std::string& text) {
    std::vector<std::string> result;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) result.push_back(line);
    return result;
}

}  // namespace lanecast::testing
