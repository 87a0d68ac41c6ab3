// Shapes files (TOML) of slosh lagrange: parse and build every deflection shape, evaluated over
// the range a tank occupies.
#include "fuzz_support.hpp"
#include "verify/cases/shapes_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string path = slosh::fuzz::scratch(data, size, ".toml");
    slosh::fuzz::expected_errors_only([&] {
        const auto set = slosh::verify::load_shapes(path);
        for (const auto& s : set.shapes)
            for (double z : {-1.0, 0.0, 1.0})
                (void)s.W(z);
    });
    std::remove(path.c_str());
    return 0;
}
