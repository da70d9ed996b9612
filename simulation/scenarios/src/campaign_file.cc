// The campaign file (campaign_file.h): its reader, and each cell's scenario
// as the base scenario's YAML tree with the cell's scalars set in it.
#include "foa/simulation/campaign_file.h"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <unordered_set>
#include <vector>

#include "foa/check.h"
#include "foa/input_error.h"
#include "foa/io/text_file.h"
#include "foa/simulation/demo_scenario.h"
#include "foa/simulation/experiment_scenario.h"
#include "internal/yaml_reader.h"

namespace foa::simulation {
namespace {

using internal::YamlReader;

std::vector<std::string> SplitKey(const std::string& key) {
  std::vector<std::string> segments(1);
  for (char c : key) {
    if (c == '.') {
      segments.emplace_back();
    } else {
      segments.back() += c;
    }
  }
  return segments;
}

bool IsIndex(const std::string& segment) {
  if (segment.empty() || segment.size() > 9) return false;
  for (char c : segment) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  }
  return true;
}

// Sets the scalar at `key` of `root` (missing maps on the way are made) to
// `value`, and returns ""; or, for a path that runs through a scalar or past
// a list's end, or that ends on a map or a list, says why it cannot.
std::string SetScalar(YAML::Node root, const std::string& key, const std::string& value) {
  const std::vector<std::string> segments = SplitKey(key);
  YAML::Node node = root;
  std::string path;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const std::string& segment = segments[i];
    YAML::Node child;
    if (node.IsSequence()) {
      if (!IsIndex(segment) || std::stoul(segment) >= node.size()) {
        return "'" + path + "' is a list of " + std::to_string(node.size()) +
               " elements: it has no element '" + segment + "'";
      }
      child.reset(node[std::stoul(segment)]);
    } else if (node.IsMap() || node.IsNull()) {
      child.reset(node[segment]);
    } else {
      return "'" + path + "' is a scalar: it has no field '" + segment + "'";
    }
    path += (path.empty() ? "" : ".") + segment;
    const bool last = i + 1 == segments.size();
    if (last) {
      if (child.IsMap() || child.IsSequence()) {
        return "'" + path + "' is a " + (child.IsMap() ? "map" : "list") +
               ", not a scalar: name one of its fields";
      }
      child = value;
    } else if (!child.IsDefined() || child.IsNull()) {
      child = YAML::Node(YAML::NodeType::Map);
    }
    node.reset(child);
  }
  return "";
}

// Parses `text` as the base's scenario, for its errors alone.
void ParseBase(CampaignBase base, const std::string& text, const std::string& source) {
  switch (base) {
    case CampaignBase::kDemo:
      ParseDemoScenario(text, source);
      return;
    case CampaignBase::kLine:
      ParseLineScenario(text, source);
      return;
    case CampaignBase::kCircle:
      ParseCircleScenario(text, source);
      return;
  }
}

std::string Emit(const YAML::Node& root) {
  YAML::Emitter out;
  out << root;
  return std::string(out.c_str()) + "\n";
}

// The values of one axis: a list of distinct scalars, or {from: A, count: N},
// the integers A .. A + N - 1.
std::vector<std::string> ReadValues(const YamlReader& node) {
  std::vector<std::string> values;
  if (node.IsMap()) {
    node.RejectUnknownKeys({"from", "count"});
    const std::uint64_t from = node.Child("from").Seed();
    const YamlReader count_node = node.Child("count");
    const long long count = count_node.Integer(1, kMaxCampaignCells);
    if (std::numeric_limits<std::uint64_t>::max() - from < static_cast<std::uint64_t>(count - 1)) {
      count_node.Fail("runs past 18446744073709551615 from " + std::to_string(from));
    }
    for (long long i = 0; i < count; ++i) values.push_back(std::to_string(from + i));
    return values;
  }
  const std::vector<YamlReader> elements = node.Elements();
  if (elements.empty()) node.Fail("an axis needs at least one value");
  std::unordered_set<std::string> seen;
  for (const YamlReader& element : elements) {
    const std::string value = element.String();
    if (!seen.insert(value).second) element.Fail("the value '" + value + "' is given twice");
    values.push_back(value);
  }
  return values;
}

// Tries each axis alone, at its first value, through the base's reader: a
// key it does not know, or one that names no scalar, is the campaign's
// error, at the axis.
void CheckAxisKey(const CampaignFile& campaign, const GridAxis& axis, const YamlReader& at) {
  YAML::Node root = YAML::Load(campaign.scenario_text);
  const std::string why = SetScalar(root, axis.key, axis.values.front());
  if (!why.empty()) {
    at.Fail("not a scalar of the " + std::string(CampaignBaseName(campaign.base)) +
            " scenario: " + why);
  }
  try {
    ParseBase(campaign.base, Emit(root), "cell");
  } catch (const InputError& error) {
    if (error.message().rfind("unknown field", 0) == 0) {
      at.Fail("not a key of the " + std::string(CampaignBaseName(campaign.base)) +
              " scenario: " + error.location() + ": " + error.message());
    }
    // A map or list the base's text does not spell out, made a map or a
    // scalar by the key: "/cameras/x: must be a list".
    std::string path;
    for (const std::string& segment : SplitKey(axis.key)) path += "/" + segment;
    const bool structural = error.message().rfind("must be a list", 0) == 0 ||
                            error.message().rfind("must be a map", 0) == 0 ||
                            error.message().rfind("must be a point", 0) == 0;
    if (structural && path.rfind(error.location(), 0) == 0) {
      at.Fail("not a scalar of the " + std::string(CampaignBaseName(campaign.base)) +
              " scenario: " + error.location() + ": " + error.message());
    }
    // A bad value is its cells' failure, not the campaign's.
  }
}

}  // namespace

const char* CampaignBaseName(CampaignBase base) {
  switch (base) {
    case CampaignBase::kDemo:
      return "demo";
    case CampaignBase::kLine:
      return "line";
    case CampaignBase::kCircle:
      return "circle";
  }
  return "?";
}

long long CampaignFile::num_cells() const {
  long long cells = 1;
  for (const GridAxis& axis : axes) cells *= static_cast<long long>(axis.values.size());
  return cells;
}

int CampaignFile::seed_axis() const {
  for (std::size_t i = 0; i < axes.size(); ++i) {
    if (axes[i].key == "seed") return static_cast<int>(i);
  }
  return -1;
}

std::vector<std::string> CampaignFile::CellValues(long long cell) const {
  std::vector<std::string> values(axes.size());
  for (std::size_t i = axes.size(); i-- > 0;) {
    const long long size = static_cast<long long>(axes[i].values.size());
    values[i] = axes[i].values[static_cast<std::size_t>(cell % size)];
    cell /= size;
  }
  return values;
}

std::string CampaignFile::CellLabel(long long cell) const {
  const std::vector<std::string> values = CellValues(cell);
  std::string label;
  for (std::size_t i = 0; i < axes.size(); ++i) {
    label += (i == 0 ? "" : ", ") + axes[i].key + "=" + values[i];
  }
  return label;
}

std::string CampaignFile::CellScenarioText(long long cell) const {
  const std::vector<std::string> values = CellValues(cell);
  YAML::Node root = YAML::Load(scenario_text);
  for (std::size_t i = 0; i < axes.size(); ++i) {
    const std::string why = SetScalar(root, axes[i].key, values[i]);
    // Each key was set alone when the file was read, and no key lies inside
    // another, so every cell's keys can be set.
    FOA_CHECK(why.empty()) << "cell " << cell << ": " << why;
  }
  return Emit(root);
}

std::string CampaignFile::Fingerprint() const {
  // FNV-1a, 64 bits, over the parts with a separator no YAML text holds.
  std::uint64_t hash = 14695981039346656037ULL;
  const auto add = [&hash](const std::string& part) {
    for (unsigned char c : part + '\x1f') {
      hash ^= c;
      hash *= 1099511628211ULL;
    }
  };
  // Each list with its length first, so that no two campaigns give one
  // sequence of parts.
  add(CampaignBaseName(base));
  add(scenario_text);
  add(std::to_string(strategies.size()));
  for (const std::string& strategy : strategies) add(strategy);
  add(std::to_string(axes.size()));
  for (const GridAxis& axis : axes) {
    add(axis.key);
    add(std::to_string(axis.values.size()));
    for (const std::string& value : axis.values) add(value);
  }
  static const char kHex[] = "0123456789abcdef";
  std::string digest(16, '0');
  for (int i = 15; i >= 0; --i, hash >>= 4) digest[static_cast<std::size_t>(i)] = kHex[hash & 15];
  return digest;
}

CampaignFile ParseCampaignFile(const std::string& text, const std::string& source,
                               const std::string& base_directory, std::int64_t max_input_bytes) {
  const YamlReader root = YamlReader::Parse(text, source);
  root.RejectUnknownKeys({"name", "base", "scenario", "strategies", "grid"});
  CampaignFile campaign;
  campaign.source = source;
  if (const auto name = root.Find("name")) {
    campaign.name = name->String();
    if (campaign.name.empty()) name->Fail("must not be empty");
  }
  const std::string base = root.Child("base").Choice({"demo", "line", "circle"});
  campaign.base = base == "demo"   ? CampaignBase::kDemo
                  : base == "line" ? CampaignBase::kLine
                                   : CampaignBase::kCircle;
  if (const auto scenario = root.Find("scenario")) {
    const std::filesystem::path path(scenario->String());
    campaign.scenario_path =
        (path.is_relative() ? std::filesystem::path(base_directory) / path : path).string();
    campaign.scenario_text = io::ReadTextFile(campaign.scenario_path, max_input_bytes);
    ParseBase(campaign.base, campaign.scenario_text, campaign.scenario_path);
  } else {
    // The experiments' defaults are their scenarios' defaults: an empty map.
    campaign.scenario_text =
        campaign.base == CampaignBase::kDemo ? DefaultDemoScenarioText() : std::string("{}\n");
  }
  if (const auto strategies = root.Find("strategies")) {
    for (const YamlReader& element : strategies->Elements()) {
      const std::string name = element.String();
      for (const std::string& earlier : campaign.strategies) {
        if (earlier == name) element.Fail("the strategy '" + name + "' is given twice");
      }
      campaign.strategies.push_back(name);
    }
    if (campaign.strategies.empty()) strategies->Fail("name at least one strategy");
  }
  const YamlReader grid = root.Child("grid");
  const std::vector<YamlReader::Entry> entries = grid.Entries();
  if (entries.empty()) grid.Fail("the grid needs at least one axis");
  long long cells = 1;
  for (const YamlReader::Entry& entry : entries) {
    if (entry.key == "strategies" || entry.key.rfind("strategies.", 0) == 0) {
      entry.at_key.Fail("the strategies are the campaign's `strategies:`, not an axis");
    }
    for (const std::string& segment : SplitKey(entry.key)) {
      if (segment.empty()) entry.at_key.Fail("a key is field names joined by '.'");
    }
    for (const GridAxis& earlier : campaign.axes) {
      const auto inside = [](const std::string& key, const std::string& outer) {
        return key.size() > outer.size() && key.rfind(outer + ".", 0) == 0;
      };
      if (inside(entry.key, earlier.key) || inside(earlier.key, entry.key)) {
        entry.at_key.Fail("overlaps the axis '" + earlier.key + "': one sets a field of the other");
      }
    }
    GridAxis axis{entry.key, ReadValues(entry.value)};
    cells *= static_cast<long long>(axis.values.size());
    if (cells > kMaxCampaignCells) {
      entry.value.Fail("the grid has more than " + std::to_string(kMaxCampaignCells) + " cells");
    }
    CheckAxisKey(campaign, axis, entry.at_key);
    campaign.axes.push_back(std::move(axis));
  }
  return campaign;
}

CampaignFile LoadCampaignFile(const std::string& path, std::int64_t max_input_bytes) {
  return ParseCampaignFile(io::ReadTextFile(path, max_input_bytes), path,
                           std::filesystem::path(path).parent_path().string(), max_input_bytes);
}

}  // namespace foa::simulation
