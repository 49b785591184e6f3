// Mutated copies of the demo cell (truncated, bytes replaced, bits flipped), deterministic by index,
// for the robustness tests of the loader (tests/charts) and of what is built on it (tests/planner); and
// the /vsimem read and write that the chart tests share.
#pragma once

#include <cpl_vsi.h>

#include <random>
#include <string>
#include <vector>

namespace bargepilot::charts::testing {

inline std::vector<unsigned char> read_vsi(const std::string& path) {
  std::vector<unsigned char> bytes;
  VSILFILE* f = VSIFOpenL(path.c_str(), "rb");
  if (!f) return bytes;
  unsigned char buf[4096];
  for (std::size_t n; (n = VSIFReadL(buf, 1, sizeof buf, f)) > 0;) bytes.insert(bytes.end(), buf, buf + n);
  VSIFCloseL(f);
  return bytes;
}

inline bool write_vsi(const std::string& path, const std::vector<unsigned char>& bytes) {
  VSILFILE* f = VSIFOpenL(path.c_str(), "wb");
  if (!f) return false;
  VSIFWriteL(bytes.data(), 1, bytes.size(), f);
  VSIFCloseL(f);
  return true;
}

/// Mutant i of `original`: i % 3 == 0 truncated anywhere, 1: 1..16 random bytes replaced, 2: 1..4
/// single bit flips biased to the record leaders and directories. A failure is reproducible by index.
inline std::vector<unsigned char> mutant(const std::vector<unsigned char>& original, int i) {
  std::mt19937 rng(static_cast<unsigned>(i));
  std::vector<unsigned char> bytes = original;
  std::uniform_int_distribution<std::size_t> pos(0, bytes.size() - 1);
  switch (i % 3) {
    case 0:
      bytes.resize(pos(rng));
      break;
    case 1: {
      const int n = 1 + static_cast<int>(rng() % 16);
      for (int k = 0; k < n; ++k) bytes[pos(rng)] = static_cast<unsigned char>(rng());
      break;
    }
    default: {
      const int n = 1 + static_cast<int>(rng() % 4);
      for (int k = 0; k < n; ++k) {
        const std::size_t p = (k % 2 == 0) ? pos(rng) % 256 : pos(rng);
        bytes[p] ^= static_cast<unsigned char>(1u << (rng() % 8));
      }
    }
  }
  return bytes;
}

}  // namespace bargepilot::charts::testing
