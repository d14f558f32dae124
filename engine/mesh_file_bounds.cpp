#include "engine/mesh_file_bounds.h"

#include <fstream>
#include <sstream>

namespace griplab::engine {
namespace {

/// A PLY header: its element counts, or why it is unusable.
std::string ply_problem(const std::filesystem::path& file, std::uintmax_t bytes,
                        const MeshFileLimits& limits) {
  std::ifstream in(file, std::ios::binary);
  std::string line;
  std::size_t read = 0;
  std::uint64_t vertices = 0;
  std::uint64_t faces = 0;
  bool ended = false;
  // Not a PLY header at all: the loader says what it is not.
  if (!std::getline(in, line) || (line != "ply" && line != "ply\r")) return {};
  read = line.size() + 1;
  while (read < limits.max_header_bytes && std::getline(in, line)) {
    read += line.size() + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line == "end_header") {
      ended = true;
      break;
    }
    std::istringstream words(line);
    std::string keyword;
    std::string element;
    std::string count;
    words >> keyword >> element >> count;
    if (keyword != "element") continue;
    std::uint64_t n = 0;
    for (const char c : count) {
      if (c < '0' || c > '9' || n > (UINT64_MAX - 9) / 10) return "header line '" + line + "': not a count";
      n = 10 * n + static_cast<std::uint64_t>(c - '0');
    }
    if (element == "vertex") vertices = n;
    if (element == "face") faces = n;
  }
  if (!ended) {
    return "PLY header has no end_header line in its first " +
           std::to_string(limits.max_header_bytes) + " bytes";
  }
  if (vertices > limits.max_vertices || faces > limits.max_faces) {
    return "PLY header declares " + std::to_string(vertices) + " vertices and " +
           std::to_string(faces) + " faces: at most " + std::to_string(limits.max_vertices) +
           " and " + std::to_string(limits.max_faces);
  }
  // Every element takes at least two bytes (a value and a separator, or a binary value).
  const std::uintmax_t data = bytes > read ? bytes - read : 0;
  if (2 * (vertices + faces) > data) {
    return "PLY header declares " + std::to_string(vertices) + " vertices and " +
           std::to_string(faces) + " faces, more than its " + std::to_string(data) +
           " bytes of data can hold (truncated?)";
  }
  return {};
}

}  // namespace

std::string mesh_file_bounds_problem(const std::filesystem::path& file, const std::string& ext,
                                     const MeshFileLimits& limits) {
  std::error_code error;
  const std::uintmax_t bytes = std::filesystem::file_size(file, error);
  if (error) return "size unreadable: " + error.message();
  if (bytes == 0) return "is empty";
  if (bytes > limits.max_bytes) {
    return std::to_string(bytes) + " bytes: more than the " + std::to_string(limits.max_bytes) +
           "-byte limit for a mesh file";
  }
  if (ext == ".ply") return ply_problem(file, bytes, limits);
  return {};
}

}  // namespace griplab::engine
