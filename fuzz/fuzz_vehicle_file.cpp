// Vehicle files (TOML) of slosh vehicle: parse and validate beams, joints, masses and tanks (a
// tank's case file is read from beside the scratch file, so most inputs stop at the first tank).
#include "fuzz_support.hpp"
#include "verify/cases/vehicle_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string path = slosh::fuzz::scratch(data, size, ".toml");
    slosh::fuzz::expected_errors_only([&] { (void)slosh::verify::load_vehicle(path); });
    std::remove(path.c_str());
    return 0;
}
