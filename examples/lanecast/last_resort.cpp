#include "last_resort.hpp"

#include <lanecast/scenefile/atomic_file.hpp>

#include <cstdlib>
#include <exception>
#include <new>

#include <unistd.h>

namespace lanecast::cli {
namespace {

[[noreturn]] void on_terminate() noexcept {
    scenefile::remove_pending_temps();
    bool memory = false;
    if (const std::exception_ptr e = std::current_exception()) {
        try {
            std::rethrow_exception(e);
        } catch (const std::bad_alloc&) {
            memory = true;
        } catch (...) {
        }
    }
    if (memory) {
        // No allocation: there may be no memory for one.
        constexpr char line[] = "lanecast: out of memory\n";
        [[maybe_unused]] const auto written = ::write(STDERR_FILENO, line, sizeof line - 1);
        ::_exit(2);
    }
    std::abort();
}

}  // namespace

void install_last_resort() noexcept { std::set_terminate(on_terminate); }

}  // namespace lanecast::cli
