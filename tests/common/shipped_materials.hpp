#pragma once
// The calibrated materials shipped in data/materials, with the sphere radius each was
// calibrated at: the one list the shipped-material tests read, so that a new file is
// added in one place.

#include <array>
#include <filesystem>

namespace tbmdem::test {

struct ShippedMaterialFile {
  const char* name;  ///< data/materials/<name>.toml
  double radius_mm;  ///< its preset's sphere radius
};

inline constexpr std::array<ShippedMaterialFile, 4> kShippedMaterials{
    {{"granite-coarse", 4.0}, {"granite-paper", 2.7}, {"granite-fine", 2.0}, {"granite-coarse-parallel-bond", 4.0}}};

/// The material's file in the source tree.
inline std::filesystem::path shipped_material_file(const char* name) {
  auto file = std::filesystem::path(TBMDEM_SOURCE_DIR) / "data/materials" / name;
  file += ".toml";
  return file;
}

}  // namespace tbmdem::test
