#include "cli_run.hpp"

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

std::vector<std::string> CliTest::lines(const std::string& text) {
    std::vector<std::string> result;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) result.push_back(line);
    return result;
}

}  // namespace lanecast::testing
