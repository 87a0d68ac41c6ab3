// Plain contour files: parse, validate, close and clip at mid height.
#include "fuzz_support.hpp"
#include "verify/cases/tank_case.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string path = slosh::fuzz::scratch(data, size, ".txt");
    slosh::fuzz::expected_errors_only([&] {
        const auto c = slosh::verify::load_contour_file(path);
        const auto loop = c.contour.close();
        slosh::mesh::clip(loop, 0.5 * (loop.z_min + loop.z_max));
    });
    std::remove(path.c_str());
    return 0;
}
