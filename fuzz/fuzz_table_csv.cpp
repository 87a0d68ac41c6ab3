// Table CSV files: parse and build a checked wall from the default columns.
#include "fuzz_support.hpp"
#include "verify/tables/table_contour.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string path = slosh::fuzz::scratch(data, size, ".csv");
    slosh::fuzz::expected_errors_only([&] {
        const auto t = slosh::verify::read_csv(path);
        const auto wall = slosh::verify::contour_from_table(t, slosh::verify::TableColumns{});
        (void)wall.wall->point(0.5);
    });
    std::remove(path.c_str());
    return 0;
}
