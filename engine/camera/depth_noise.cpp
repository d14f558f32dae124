#include "engine/camera/depth_noise.h"

#include "engine/random.h"

#include <cmath>
#include <limits>

namespace griplab::engine {
namespace {

/// A silhouette or a step: a 4-neighbour without a return or farther than `jump` in depth.
bool at_depth_edge(const DepthFrame& f, int u, int v, double jump) {
  const double z = f.depth_m[f.index(u, v)];
  const int du[4] = {1, -1, 0, 0};
  const int dv[4] = {0, 0, 1, -1};
  for (int k = 0; k < 4; ++k) {
    const int uu = u + du[k];
    const int vv = v + dv[k];
    if (uu < 0 || vv < 0 || uu >= f.width || vv >= f.height) continue;
    const double n = f.depth_m[f.index(uu, vv)];
    if (!std::isfinite(n) || std::abs(n - z) > jump) return true;
  }
  return false;
}

}  // namespace

DepthFrame with_noise(const DepthFrame& ideal, const PinholeCamera& camera, const DepthNoise& noise,
                      std::uint64_t seed) {
  DepthFrame out = ideal;
  Rng rng(seed);
  const Eigen::Matrix3d& R_WC = camera.T_W_C.linear();
  for (int v = 0; v < ideal.height; ++v) {
    for (int u = 0; u < ideal.width; ++u) {
      const std::size_t i = ideal.index(u, v);
      const double z = ideal.depth_m[i];
      if (!std::isfinite(z)) continue;
      const double e = rng.standard_normal();  // drawn for every return, so the stream does not depend on drops
      const Eigen::Vector3d ray_W = (R_WC * camera.ray_C(u, v)).normalized();
      const bool grazing = std::abs(ray_W.dot(ideal.normal_W[i])) < noise.grazing_min_cos;
      if (grazing || at_depth_edge(ideal, u, v, noise.edge_jump_m)) {
        out.depth_m[i] = std::numeric_limits<double>::quiet_NaN();
        continue;
      }
      out.depth_m[i] = z + noise.sigma_m(z) * e;
    }
  }
  return out;
}

}  // namespace griplab::engine
