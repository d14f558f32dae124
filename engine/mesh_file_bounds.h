#pragma once
// Checks a mesh file's size and the element counts its header declares, before a loader
// allocates anything for them: a PLY header claiming 1e11 vertices, or one whose header
// never ends, is refused here instead of growing memory or spinning (assimp trusts both).

#include <cstdint>
#include <filesystem>
#include <string>

namespace griplab::engine {

struct MeshFileLimits {
  std::uintmax_t max_bytes = 512ull << 20;   ///< 512 MiB
  std::uint64_t max_vertices = 10'000'000;
  std::uint64_t max_faces = 20'000'000;
  std::size_t max_header_bytes = 64 << 10;  ///< a PLY header must end within this
};

/// Empty if `file` (extension `ext`, lower case with its dot) is within `limits` and its
/// header's counts fit in the file; otherwise why not, as a sentence for an error message.
[[nodiscard]] std::string mesh_file_bounds_problem(const std::filesystem::path& file,
                                                   const std::string& ext,
                                                   const MeshFileLimits& limits = {});

}  // namespace griplab::engine
