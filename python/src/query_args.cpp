#include "query_args.hpp"

#include <lanecast/threads.hpp>

#include <pybind11/pybind11.h>

namespace lanecast::python {

unsigned thread_count(int threads) {
    if (std::string why = check_threads(threads); !why.empty()) throw pybind11::value_error(why);
    return static_cast<unsigned>(threads);
}

void raise_status(Status status, bool f32) {
    const char* argument = status != Status::unsupported_precision ? ""
                           : f32                                   ? "precision='float': "
                                                                   : "precision='double': ";
    throw pybind11::value_error(std::string(argument) + to_string(status));
}

}  // namespace lanecast::python
