// Case files (TOML): parse, validate and close the contour.
#include "fuzz_support.hpp"
#include "verify/cases/tank_case.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string path = slosh::fuzz::scratch(data, size, ".toml");
    slosh::fuzz::expected_errors_only([&] {
        const auto c = slosh::verify::load_case(path);
        const auto loop = c.contour.close();
        for (double h : c.fills) slosh::mesh::clip(loop, h);
    });
    std::remove(path.c_str());
    return 0;
}
