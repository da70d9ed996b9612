// A reader of the replay container (docs/replay.md) for the tests of the
// recorder and of the demo's replay: the header as JSON and each section's
// values as doubles, read byte by byte as the document says, apart from the
// page's decoder (replay_data.js), which tests/replay/ checks.
#pragma once

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace foa::simulation {

class ReplayReader {
 public:
  explicit ReplayReader(const std::string& bytes) : bytes_(bytes) {
    EXPECT_EQ(bytes.substr(0, 4), "FOAR");
    const std::uint32_t length = Unsigned(4, 4);
    header = nlohmann::json::parse(bytes.substr(8, length));
    data_start_ = (8 + length + 7) / 8 * 8;
  }

  // The values of section `name`, in order; empty (and a failure) when absent.
  std::vector<double> Values(const std::string& name) const {
    for (const nlohmann::json& section : header["sections"]) {
      if (section["name"] != name) continue;
      const std::string type = section["type"];
      const int width = type == "u8" || type == "i8" ? 1 : type == "u16" ? 2 : 4;
      const std::size_t begin = data_start_ + section["offset"].get<std::size_t>();
      std::vector<double> values;
      for (std::size_t i = 0; i < section["length"].get<std::size_t>(); ++i) {
        const std::uint32_t bits = Unsigned(begin + i * width, width);
        if (type == "f32") {
          values.push_back(std::bit_cast<float>(bits));
        } else if (type == "i8") {
          values.push_back(static_cast<std::int8_t>(bits));
        } else {
          values.push_back(bits);
        }
      }
      return values;
    }
    ADD_FAILURE() << "no section " << name;
    return {};
  }

  bool Has(const std::string& name) const {
    for (const nlohmann::json& section : header["sections"]) {
      if (section["name"] == name) return true;
    }
    return false;
  }

  // Where the data area begins: the header padded to 8 bytes.
  std::size_t data_start() const { return data_start_; }

  nlohmann::json header;

 private:
  // The little-endian unsigned of `width` bytes at `at`.
  std::uint32_t Unsigned(std::size_t at, int width) const {
    std::uint32_t value = 0;
    for (int i = width - 1; i >= 0; --i) {
      value = value << 8 | static_cast<std::uint8_t>(bytes_.at(at + i));
    }
    return value;
  }

  const std::string& bytes_;
  std::size_t data_start_ = 0;
};

}  // namespace foa::simulation
