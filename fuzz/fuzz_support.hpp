#pragma once
// Shared by the fuzz targets: the input as a scratch file, and the exceptions that are the tool's
// documented answers to bad input (anything else escaping is a bug the fuzzer reports).
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <unistd.h>

#include "fem/slosh_problem.hpp"
#include "mesh/mesher.hpp"
#include "verify/cases/units.hpp"

namespace slosh::fuzz {

inline std::string scratch(const uint8_t* data, size_t size, const char* suffix) {
    const std::string path = "/tmp/slosh_fuzz_" + std::to_string(::getpid()) + suffix;
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    return path;
}

template <class F> void expected_errors_only(F f) {
    try {
        f();
    } catch (const verify::InputError&) {
    } catch (const mesh::ContourError&) {
    } catch (const mesh::MeshError&) {
    } catch (const fem::NumericalError&) {
    }
}

} // namespace slosh::fuzz
