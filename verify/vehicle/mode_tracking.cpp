#include "verify/vehicle/mode_tracking.hpp"

#include <algorithm>
#include <tuple>

namespace slosh::verify {

double modal_assurance(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    const double aa = a.squaredNorm(), bb = b.squaredNorm();
    if (!(aa > 0) || !(bb > 0))
        return 0;
    const double ab = a.dot(b);
    return ab * ab / (aa * bb);
}

std::vector<std::vector<int>> track_modes(const std::vector<std::vector<Eigen::VectorXd>>& shapes) {
    std::vector<std::vector<int>> track(shapes.size());
    int tracks = 0;
    for (std::size_t t = 0; t < shapes.size(); ++t) {
        track[t].assign(shapes[t].size(), -1);
        if (t > 0) {
            // (MAC, mode now, mode before): the best pairs first.
            std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;
            for (std::size_t k = 0; k < shapes[t].size(); ++k)
                for (std::size_t j = 0; j < shapes[t - 1].size(); ++j) {
                    const double mac = modal_assurance(shapes[t][k], shapes[t - 1][j]);
                    if (mac >= least_track_mac)
                        pairs.emplace_back(mac, k, j);
                }
            std::sort(pairs.begin(), pairs.end(),
                      [](const auto& a, const auto& b) { return std::get<0>(a) > std::get<0>(b); });
            std::vector<char> taken(shapes[t - 1].size(), 0);
            for (const auto& [mac, k, j] : pairs)
                if (track[t][k] < 0 && !taken[j])
                    track[t][k] = track[t - 1][j], taken[j] = 1;
        }
        for (auto& id : track[t])
            if (id < 0)
                id = tracks++;
    }
    return track;
}

} // namespace slosh::verify
