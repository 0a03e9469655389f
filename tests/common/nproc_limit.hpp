#pragma once
/// \file nproc_limit.hpp
/// Forked children for tests that could start too many threads (docs/design.md §17): a child
/// under RLIMIT_AS, so that a regression cannot load the machine, and a child under
/// RLIMIT_NPROC = 1, which refuses every new thread, but only to an unprivileged user (root is
/// exempt), so a root test process becomes "nobody" there first.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <pthread.h>

#include <functional>
#include <string>

namespace lctest {

/// Runs `body` in a forked child and returns what it returned ("" = passed, else what failed,
/// or "skip: WHY"), or how the child ended when it did not return.
inline std::string in_child(const std::function<std::string()>& body) {
    int ends[2];
    if (::pipe(ends) != 0) return "no pipe";
    const pid_t pid = ::fork();
    if (pid == 0) {
        const std::string result = body();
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
    if (WIFSIGNALED(status)) return "the child ended by signal " + std::to_string(WTERMSIG(status));
    if (WEXITSTATUS(status) != 0) return "the child exited with status " + std::to_string(WEXITSTATUS(status));
    return result;
}

/// `body` in a child whose address space is limited to `bytes` (a few hundred threads' stacks
/// at 1 GiB: a thread count let through by mistake fails there, not on the machine);
/// RLIM_INFINITY leaves the limit as it is.
inline std::string under_address_limit(rlim_t bytes, const std::function<std::string()>& body) {
    return in_child([&]() -> std::string {
        const rlimit limit{bytes, bytes};
        if (bytes != RLIM_INFINITY && ::setrlimit(RLIMIT_AS, &limit) != 0) return "cannot set RLIMIT_AS";
        return body();
    });
}

extern "C" inline void* lctest_no_work(void*) { return nullptr; }

/// `body` in a child that took user 65534 (when root) and RLIMIT_NPROC = 1, once a thread was
/// seen refused there; "skip: WHY" when the limit cannot be tested here.
inline std::string under_nproc_limit(const std::function<std::string()>& body) {
    return in_child([&]() -> std::string {
        const rlimit one{1, 1};
        pthread_t id;
        if (::geteuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0))
            return "skip: cannot switch to the user nobody (65534)";
        if (::setrlimit(RLIMIT_NPROC, &one) != 0) return "skip: cannot set RLIMIT_NPROC";
        if (::pthread_create(&id, nullptr, lctest_no_work, nullptr) == 0)
            return "skip: RLIMIT_NPROC does not refuse threads to this user here (CAP_SYS_RESOURCE?)";
        return body();
    });
}

}  // namespace lctest
