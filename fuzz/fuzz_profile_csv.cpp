// Flight profiles (CSV) of slosh profile: strict CSV, the columns, units and times.
#include "fuzz_support.hpp"
#include "verify/analysis/flight_profile.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string path = slosh::fuzz::scratch(data, size, ".csv");
    slosh::fuzz::expected_errors_only([&] { (void)slosh::verify::read_profile(path); });
    std::remove(path.c_str());
    return 0;
}
