// Everything a generated drive program includes: the element kernels and the
// program's main.
#ifndef BELTC_RUNTIME_DRIVE_HPP
#define BELTC_RUNTIME_DRIVE_HPP

#include "beltc/runtime/coupling.hpp"
#include "beltc/runtime/excitation.hpp"
#include "beltc/runtime/geometry.hpp"
#include "beltc/runtime/loads.hpp"
#include "beltc/runtime/program.hpp"
#include "beltc/runtime/slip.hpp"
#include "beltc/runtime/sources.hpp"
#include "beltc/runtime/span.hpp"
#include "beltc/runtime/tables.hpp"
#include "beltc/runtime/tensioner.hpp"

#endif  // BELTC_RUNTIME_DRIVE_HPP
