# One interface target carries the project's warnings and floating-point contract.
# -ffp-contract=off: no fused multiply-add unless written, so kernel, reference and every
# ISA round the same way and equivalence bounds mean the same on every compiler.
# -ffast-math is never used.
add_library(lanecast_warnings INTERFACE)
add_library(lanecast::warnings ALIAS lanecast_warnings)
target_compile_options(lanecast_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -ffp-contract=off)
