// The .vtu files of `modes --vtu` and `export-vtk` open in VTK's own reader (python3-vtk9) with
// the field names, the frequencies and the coordinates in the chosen unit; the .msh carries the
// element order solved.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "../cli_support.hpp"

using namespace slosh;
namespace fs = std::filesystem;

namespace {
// The Python that has VTK: the one on PATH, or Debian's own (python3-vtk9 installs there).
std::string python_with_vtk() {
    for (const char* p : {"python3", "/usr/bin/python3"})
        if (std::system((std::string(p) + " -c 'import vtk' >/dev/null 2>&1").c_str()) == 0) return p;
    return "";
}
bool have_python_vtk() { return !python_with_vtk().empty(); }

// Reads a .vtu with vtkXMLUnstructuredGridReader and prints it as JSON: bounds, cell types,
// point-data names and field data.
const char* reader = R"(import json, sys, vtk
r = vtk.vtkXMLUnstructuredGridReader()
r.SetFileName(sys.argv[1])
r.Update()
if r.GetErrorCode() != 0:
    sys.exit("vtk could not read " + sys.argv[1])
g = r.GetOutput()
pd, fd = g.GetPointData(), g.GetFieldData()
print(json.dumps({
    "points": g.GetNumberOfPoints(), "cells": g.GetNumberOfCells(), "bounds": list(g.GetBounds()),
    "types": sorted({g.GetCellType(i) for i in range(g.GetNumberOfCells())}),
    "point_data": [pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays())],
    "field_data": {fd.GetArrayName(i): fd.GetArray(i).GetValue(0) for i in range(fd.GetNumberOfArrays())}}))
)";

nlohmann::json read_vtu(const std::string& path) {
    test::TempFile script(reader, ".py");
    const fs::path out =
        fs::temp_directory_path() / ("slosh_vtk_" + std::to_string(::getpid()) + ".json");
    const std::string cmd = python_with_vtk() + " '" + script.path + "' '" + path + "' >'" + out.string() + "'";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    const auto j = nlohmann::json::parse(test::slurp(out.string()));
    fs::remove(out);
    return j;
}
} // namespace

// Flat cylinder R = 1 m at h = 1 m; in US units the wall is at 1 / 0.0254 in.
TEST(VtkOutput, ModesVtuOpensInVtkWithLagrangeCellsAndFrequencies) {
    if (!have_python_vtk())
        GTEST_SKIP() << "python3-vtk9 is not installed (scripts/setup.sh installs it)";
    test::TempFile vtu("", ".vtu"), msh("", ".msh");
    const std::string common =
        "modes --case cases/cylinder-flat.toml --fill '1 m' --element-order 3 --preset coarse "
        "--modes 2 --orders 0,1 --units us";
    const auto r = test::run_slosh(common + " --vtu " + vtu.path + " --msh " + msh.path);
    ASSERT_EQ(r.status, 0) << r.err;
    const auto json = test::run_slosh(common + " --format json");
    ASSERT_EQ(json.status, 0) << json.err;
    const auto modes = nlohmann::json::parse(json.out)["fills"][0]["modes"];

    const auto v = read_vtu(vtu.path);
    EXPECT_EQ(v["types"], nlohmann::json::array({69})); // VTK_LAGRANGE_TRIANGLE
    const double R_in = 1.0 / 0.0254;
    // Float32 coordinates: 7 significant digits.
    EXPECT_NEAR(v["bounds"][1].get<double>(), R_in, 1e-6 * R_in);
    EXPECT_NEAR(v["bounds"][5].get<double>(), R_in, 1e-6 * R_in); // the fill height, 1 m
    for (const auto& md : modes) {
        const std::string tag =
            "_m" + std::to_string(md["m"].get<int>()) + "_n" + std::to_string(md["n"].get<int>());
        const auto names = v["point_data"];
        EXPECT_NE(std::find(names.begin(), names.end(), "phi" + tag + "_per_in"), names.end())
            << tag;
        EXPECT_NE(std::find(names.begin(), names.end(), "eta" + tag + "_per_in2"), names.end())
            << tag;
        const auto& fd = v["field_data"];
        // Field data at full precision: the JSON's frequency and lambda to their printed digits.
        EXPECT_NEAR(fd["f" + tag + "_hz"].get<double>(), md["frequency_hz"].get<double>(), 1e-14);
        EXPECT_NEAR(fd["lambda" + tag].get<double>(), md["lambda"].get<double>(), 1e-14);
        EXPECT_NEAR(fd["kappa" + tag + "_per_in"].get<double>(), md["kappa_per_in"].get<double>(),
                    1e-14);
    }
    // The mesh of the order solved: 10-node triangles (Gmsh type 21).
    EXPECT_NE(test::slurp(msh.path).find(" 21 2 10 10 "), std::string::npos);
}

TEST(VtkOutput, ExportVtkOpensInVtkAndIsSmallerThanAscii) {
    if (!have_python_vtk())
        GTEST_SKIP() << "python3-vtk9 is not installed (scripts/setup.sh installs it)";
    test::TempFile bin("", ".vtu"), ascii("", ".vtu");
    const std::string common = "export-vtk --case cases/sphere.toml --fill '0 m' --preset coarse "
                               "--modes 2 --segments 24 -o ";
    ASSERT_EQ(test::run_slosh(common + bin.path).status, 0);
    ASSERT_EQ(test::run_slosh(common + ascii.path + " --vtk-format ascii").status, 0);
    EXPECT_GE(static_cast<double>(fs::file_size(ascii.path)) /
                  static_cast<double>(fs::file_size(bin.path)),
              3.0);
    const auto b = read_vtu(bin.path), a = read_vtu(ascii.path);
    EXPECT_EQ(b["types"], nlohmann::json::array({13})); // VTK_WEDGE
    EXPECT_EQ(b["points"], a["points"]);
    EXPECT_EQ(b["point_data"], a["point_data"]);
    EXPECT_NE(std::find(b["point_data"].begin(), b["point_data"].end(), "phi_m1_n1_per_m"),
              b["point_data"].end());
    EXPECT_EQ(b["field_data"], a["field_data"]);
    EXPECT_NEAR(b["bounds"][1].get<double>(), 1.0, 1e-6); // sphere R = 1 m, cut at its centre
}
