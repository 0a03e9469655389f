#pragma once
/// \file nproc_limit.hpp
/// For tests of threads that cannot be created (docs/design.md §17): RLIMIT_NPROC = 1 refuses
/// every new thread, but only to an unprivileged user (root is exempt), so a root test process
/// becomes "nobody" first, in a forked child.
#include <functional>
#include <string>

#include <pthread.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace lctest {

extern "C" inline void* lctest_no_work(void*) { return nullptr; }

/// In a child: takes user 65534 (when root) and RLIMIT_NPROC = 1, checks that a thread is
/// refused, then runs `body`. Returns what body returned ("" = passed, else what failed), or
/// "skip: WHY" when the limit cannot be tested here.
inline std::string under_nproc_limit(const std::function<std::string()>& body) {
    int ends[2];
    if (::pipe(ends) != 0) return "no pipe";
    const pid_t pid = ::fork();
    if (pid == 0) {
        const rlimit one{1, 1};
        pthread_t id;
        std::string result;
        if (::geteuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0))
            result = "skip: cannot switch to the user nobody (65534)";
        else if (::setrlimit(RLIMIT_NPROC, &one) != 0)
            result = "skip: cannot set RLIMIT_NPROC";
        else if (::pthread_create(&id, nullptr, lctest_no_work, nullptr) == 0)
            result = "skip: RLIMIT_NPROC does not refuse threads to this user here (CAP_SYS_RESOURCE?)";
        else
            result = body();
        [[maybe_unused]] const auto n = ::write(ends[1], result.data(), result.size());
        ::_exit(0);
    }
    ::close(ends[1]);
    std::string result;
    char buffer[256];
    for (ssize_t n; (n = ::read(ends[0], buffer, sizeof buffer)) > 0;) result.append(buffer, std::size_t(n));
    ::close(ends[0]);
    int status = 0;
    ::waitpid(pid, &status, 0);
    if (!WIFEXITED(status)) return "the child ended by signal " + std::to_string(WTERMSIG(status));
    return result;
}

}  // namespace lctest
