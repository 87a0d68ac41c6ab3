#include "fem/version.hpp"

#include <Eigen/Core>
#include <Spectra/Util/Version.h>
#include <cholmod.h>

namespace slosh::fem {
std::string library_versions() {
    auto s = [](int v) { return std::to_string(v); };
    return "Eigen " + s(EIGEN_WORLD_VERSION) + "." + s(EIGEN_MAJOR_VERSION) + "." + s(EIGEN_MINOR_VERSION) + ", CHOLMOD " +
           s(CHOLMOD_MAIN_VERSION) + "." + s(CHOLMOD_SUB_VERSION) + "." + s(CHOLMOD_SUBSUB_VERSION) + ", Spectra " +
           s(SPECTRA_MAJOR_VERSION) + "." + s(SPECTRA_MINOR_VERSION) + "." + s(SPECTRA_PATCH_VERSION) + ", compiler " +
           __VERSION__;
}
} // namespace slosh::fem
