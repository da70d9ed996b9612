// A campaign's outputs (campaign.h): cells.csv, summary.json, the table
// and the plots, all from the cells' results in cell order.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <system_error>
#include <vector>

#include "foa/check.h"
#include "foa/simulation/campaign.h"
#include "foa/simulation/campaign_statistics.h"
#include "foa/simulation/charts.h"
#include "foa/simulation/csv_field.h"

namespace foa::simulation {
namespace {

// The shortest text that reads back as `value`.
std::string Shortest(double value) {
  char text[32];
  const auto [end, error] = std::to_chars(text, text + sizeof text, value);
  FOA_CHECK(error == std::errc()) << "cannot format " << value;
  return std::string(text, end);
}

// A grid value in JSON: an integer or a number when the YAML text is one
// ("20", "0.3"), else a string.
nlohmann::ordered_json ValueJson(const std::string& text) {
  const char* end_of_text = text.data() + text.size();
  long long integer = 0;
  if (const auto [end, error] = std::from_chars(text.data(), end_of_text, integer);
      error == std::errc() && end == end_of_text) {
    // "010" stays a string: two values of an axis stay two.
    if (std::to_string(integer) == text) return integer;
    return text;
  }
  double number = 0.0;
  const auto [end, error] = std::from_chars(text.data(), end_of_text, number);
  if (error == std::errc() && end == end_of_text && std::isfinite(number)) {
    return number;
  }
  return text;
}

nlohmann::ordered_json NumberOrNull(double value) {
  return std::isfinite(value) ? nlohmann::ordered_json(value) : nlohmann::ordered_json();
}

nlohmann::ordered_json IntervalJson(const MeanInterval& interval) {
  return {{"n", interval.n},
          {"mean", NumberOrNull(interval.mean)},
          {"sd", NumberOrNull(interval.standard_deviation)},
          {"ci95", {NumberOrNull(interval.low), NumberOrNull(interval.high)}}};
}

// The campaign's grid points: its axes but `seed`, and the cells of each.
struct GridPoints {
  std::vector<int> axes;                              // indices into CampaignFile::axes
  std::vector<std::vector<std::string>> values;       // per point, one per axis above
  std::vector<std::vector<const CellResult*>> cells;  // per point, in cell order
  std::vector<std::string> strategies;                // of the first run that succeeded
};

GridPoints GroupCells(const CampaignFile& campaign, const std::vector<CellResult>& cells) {
  GridPoints points;
  long long count = 1;
  for (int i = 0; i < static_cast<int>(campaign.axes.size()); ++i) {
    if (i == campaign.seed_axis()) continue;
    points.axes.push_back(i);
    count *= static_cast<long long>(campaign.axes[static_cast<std::size_t>(i)].values.size());
  }
  points.values.resize(static_cast<std::size_t>(count));
  points.cells.resize(static_cast<std::size_t>(count));
  for (const CellResult& cell : cells) {
    // The point's index: the cell's values of those axes, first slowest.
    std::size_t point = 0;
    std::vector<std::string> values;
    for (int axis : points.axes) {
      const std::vector<std::string>& axis_values =
          campaign.axes[static_cast<std::size_t>(axis)].values;
      const std::string& value = cell.values[static_cast<std::size_t>(axis)];
      const auto found = std::find(axis_values.begin(), axis_values.end(), value);
      FOA_CHECK(found != axis_values.end()) << "cell " << cell.cell << " is off the grid";
      point = point * axis_values.size() + static_cast<std::size_t>(found - axis_values.begin());
      values.push_back(value);
    }
    points.values[point] = values;
    points.cells[point].push_back(&cell);
    if (cell.error.empty()) {
      if (points.strategies.empty()) points.strategies = cell.strategies;
      FOA_CHECK(cell.strategies == points.strategies)
          << "cell " << cell.cell << " ran other strategies than the cells before it";
    }
  }
  return points;
}

// Figure f of strategy s over the point's successful cells.
std::vector<double> Samples(const std::vector<const CellResult*>& cells, std::size_t s,
                            std::size_t f) {
  std::vector<double> samples;
  for (const CellResult* cell : cells) {
    if (cell->error.empty()) samples.push_back(cell->figures[s][f]);
  }
  return samples;
}

// The paired differences of figure f, strategy b minus strategy a, and their
// size relative to a in percent (empty when some a is 0).
struct Paired {
  std::vector<double> differences;
  std::vector<double> percents;
};

Paired PairedSamples(const std::vector<const CellResult*>& cells, std::size_t a, std::size_t b,
                     std::size_t f) {
  Paired paired;
  bool relative = true;
  for (const CellResult* cell : cells) {
    if (!cell->error.empty()) continue;
    const double base = cell->figures[a][f], other = cell->figures[b][f];
    paired.differences.push_back(other - base);
    relative = relative && base != 0.0;
    if (relative) paired.percents.push_back(100.0 * (other - base) / base);
  }
  if (!relative) paired.percents.clear();
  return paired;
}

std::string PairName(const GridPoints& points, std::size_t a, std::size_t b) {
  return points.strategies[b] + " - " + points.strategies[a];
}

std::string PointLabel(const CampaignFile& campaign, const GridPoints& points, std::size_t p) {
  std::string label;
  for (std::size_t i = 0; i < points.axes.size(); ++i) {
    label += (i == 0 ? "" : ", ") + campaign.axes[static_cast<std::size_t>(points.axes[i])].key +
             "=" + points.values[p][i];
  }
  return label.empty() ? "all cells" : label;
}

long long Failed(const std::vector<const CellResult*>& cells) {
  long long failed = 0;
  for (const CellResult* cell : cells) failed += !cell->error.empty();
  return failed;
}

// "7.13 [6.51, 7.76]"; "7.13" alone when n < 2.
std::string IntervalText(const MeanInterval& interval) {
  char text[96];
  if (!std::isfinite(interval.low)) {
    std::snprintf(text, sizeof text, "%.4g", interval.mean);
  } else {
    std::snprintf(text, sizeof text, "%.4g [%.4g, %.4g]", interval.mean, interval.low,
                  interval.high);
  }
  return text;
}

// The figures the table shows: the demo's tracks, RMSE and reassignments;
// an experiment's mse, variance and reassignments.
std::vector<std::size_t> TableFigures(CampaignBase base) {
  if (base == CampaignBase::kDemo) return {0, 3, 6};
  return {0, 1, 2};
}

// `text` as part of a file name: letters, digits, '.', '_' and '-' kept,
// anything else '_'.
std::string FileNamePart(const std::string& text) {
  std::string name = text;
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '_' && c != '-') c = '_';
  }
  return name;
}

// The plots of one figure against one axis: the other axes at their first
// values.
void AddPlots(const CampaignFile& campaign, const GridPoints& points, std::size_t plotted,
              OutputFolder& out) {
  const GridAxis& axis = campaign.axes[static_cast<std::size_t>(points.axes[plotted])];
  // The points along the axis: the others' first values, i.e. index
  // k * stride for the axis's value k.
  std::size_t stride = 1;
  for (std::size_t i = plotted + 1; i < points.axes.size(); ++i) {
    stride *= campaign.axes[static_cast<std::size_t>(points.axes[i])].values.size();
  }
  std::string others;
  for (std::size_t i = 0; i < points.axes.size(); ++i) {
    if (i == plotted) continue;
    const GridAxis& other = campaign.axes[static_cast<std::size_t>(points.axes[i])];
    others += (others.empty() ? ", at " : ", ") + other.key + "=" + other.values.front();
  }
  const std::vector<std::string>& figures = CampaignFigures(campaign.base);
  const std::size_t num_strategies = points.strategies.size();
  for (std::size_t f = 0; f < figures.size(); ++f) {
    IntervalChart means{
        figures[f] + " (mean, 95% interval)" + others, axis.key, figures[f], axis.values, {}};
    IntervalChart differences{figures[f] + ": paired difference (95% interval)" + others,
                              axis.key,
                              figures[f] + " difference",
                              axis.values,
                              {}};
    for (std::size_t s = 0; s < num_strategies; ++s) {
      IntervalSeries series{points.strategies[s], {}, {}, {}};
      for (std::size_t k = 0; k < axis.values.size(); ++k) {
        const MeanInterval interval = IntervalOfMean(Samples(points.cells[k * stride], s, f));
        series.means.push_back(interval.mean);
        series.lows.push_back(interval.low);
        series.highs.push_back(interval.high);
      }
      means.series.push_back(std::move(series));
      for (std::size_t a = 0; a < s; ++a) {
        IntervalSeries pair{PairName(points, a, s), {}, {}, {}};
        for (std::size_t k = 0; k < axis.values.size(); ++k) {
          const MeanInterval interval =
              IntervalOfMean(PairedSamples(points.cells[k * stride], a, s, f).differences);
          pair.means.push_back(interval.mean);
          pair.lows.push_back(interval.low);
          pair.highs.push_back(interval.high);
        }
        differences.series.push_back(std::move(pair));
      }
    }
    const std::string axis_name = FileNamePart(axis.key);
    for (const auto& [format, extension] :
         {std::pair{ImageFormat::kPng, ".png"}, std::pair{ImageFormat::kSvg, ".svg"}}) {
      out.Add(figures[f] + "-vs-" + axis_name + extension, RenderIntervalChart(means, format));
      if (num_strategies >= 2) {
        out.Add(figures[f] + "-difference-vs-" + axis_name + extension,
                RenderIntervalChart(differences, format));
      }
    }
  }
}

}  // namespace

std::string CampaignCellsCsv(const CampaignFile& campaign, const std::vector<CellResult>& cells) {
  // Fields are appended, each after a comma (not "," + field, which GCC 12
  // misreads as an overlapping copy, -Wrestrict).
  const auto field = [](std::string& line, const std::string& text) {
    line += ',';
    line += text;
  };
  std::string csv = "cell";
  for (const GridAxis& axis : campaign.axes) field(csv, CsvField(axis.key));
  field(csv, "strategy");
  const std::vector<std::string>& figures = CampaignFigures(campaign.base);
  for (const std::string& figure : figures) field(csv, figure);
  csv += ",error,seconds\n";
  for (const CellResult& cell : cells) {
    std::string front = std::to_string(cell.cell);
    for (const std::string& value : cell.values) field(front, CsvField(value));
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%.3f", cell.seconds);
    if (!cell.error.empty()) {  // no strategy, no figures
      std::string row = front;
      for (std::size_t f = 0; f <= figures.size(); ++f) field(row, "");
      field(row, CsvField(cell.error));
      field(row, seconds);
      csv += row + '\n';
      continue;
    }
    for (std::size_t s = 0; s < cell.strategies.size(); ++s) {
      std::string row = front;
      field(row, CsvField(cell.strategies[s]));
      for (double value : cell.figures[s]) field(row, Shortest(value));
      field(row, "");
      field(row, seconds);
      csv += row + '\n';
    }
  }
  return csv;
}

std::string CampaignSummaryJson(const CampaignFile& campaign,
                                const std::vector<CellResult>& cells) {
  const GridPoints points = GroupCells(campaign, cells);
  const std::vector<std::string>& figures = CampaignFigures(campaign.base);
  nlohmann::ordered_json json;
  json["campaign"] = campaign.name;
  json["base"] = CampaignBaseName(campaign.base);
  json["scenario"] = campaign.scenario_path.empty()
                         ? nlohmann::ordered_json()
                         : nlohmann::ordered_json(campaign.scenario_path);
  json["fingerprint"] = campaign.Fingerprint();
  json["cells"] = static_cast<long long>(cells.size());
  long long failed = 0;
  for (const CellResult& cell : cells) failed += !cell.error.empty();
  json["failed_cells"] = failed;
  json["axes"] = nlohmann::ordered_json::array();
  for (const GridAxis& axis : campaign.axes) {
    nlohmann::ordered_json values = nlohmann::ordered_json::array();
    for (const std::string& value : axis.values) values.push_back(ValueJson(value));
    json["axes"].push_back({{"key", axis.key}, {"values", values}});
  }
  json["strategies"] = points.strategies;
  json["figures"] = figures;
  json["points"] = nlohmann::ordered_json::array();
  for (std::size_t p = 0; p < points.cells.size(); ++p) {
    nlohmann::ordered_json point;
    nlohmann::ordered_json values = nlohmann::ordered_json::object();
    for (std::size_t i = 0; i < points.axes.size(); ++i) {
      values[campaign.axes[static_cast<std::size_t>(points.axes[i])].key] =
          ValueJson(points.values[p][i]);
    }
    point["values"] = values;
    point["cells"] = static_cast<long long>(points.cells[p].size());
    point["failed"] = Failed(points.cells[p]);
    nlohmann::ordered_json strategies = nlohmann::ordered_json::object();
    nlohmann::ordered_json differences = nlohmann::ordered_json::object();
    for (std::size_t s = 0; s < points.strategies.size(); ++s) {
      nlohmann::ordered_json figure_json = nlohmann::ordered_json::object();
      for (std::size_t f = 0; f < figures.size(); ++f) {
        figure_json[figures[f]] = IntervalJson(IntervalOfMean(Samples(points.cells[p], s, f)));
      }
      strategies[points.strategies[s]] = figure_json;
      for (std::size_t a = 0; a < s; ++a) {
        nlohmann::ordered_json pair = nlohmann::ordered_json::object();
        for (std::size_t f = 0; f < figures.size(); ++f) {
          const Paired paired = PairedSamples(points.cells[p], a, s, f);
          nlohmann::ordered_json difference = IntervalJson(IntervalOfMean(paired.differences));
          difference["percent"] = paired.percents.empty()
                                      ? nlohmann::ordered_json()
                                      : IntervalJson(IntervalOfMean(paired.percents));
          pair[figures[f]] = difference;
        }
        differences[PairName(points, a, s)] = pair;
      }
    }
    point["strategies"] = strategies;
    point["differences"] = differences;
    json["points"].push_back(point);
  }
  return json.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

std::string CampaignTable(const CampaignFile& campaign, const std::vector<CellResult>& cells) {
  const GridPoints points = GroupCells(campaign, cells);
  const std::vector<std::string>& figures = CampaignFigures(campaign.base);
  const std::vector<std::size_t> shown = TableFigures(campaign.base);
  std::string table;
  char line[512];
  for (std::size_t p = 0; p < points.cells.size(); ++p) {
    const long long failed = Failed(points.cells[p]);
    std::snprintf(line, sizeof line, "%s: %lld cells%s\n", PointLabel(campaign, points, p).c_str(),
                  static_cast<long long>(points.cells[p].size()) - failed,
                  failed > 0 ? (", " + std::to_string(failed) + " failed").c_str() : "");
    table += line;
    std::snprintf(line, sizeof line, "  %-22s", "strategy");
    table += line;
    for (std::size_t f : shown) {
      std::snprintf(line, sizeof line, " %-30s", figures[f].c_str());
      table += line;
    }
    table += "\n";
    const auto row = [&](const std::string& name, const auto& samples_of) {
      std::snprintf(line, sizeof line, "  %-22s", name.c_str());
      table += line;
      for (std::size_t f : shown) {
        std::snprintf(line, sizeof line, " %-30s",
                      IntervalText(IntervalOfMean(samples_of(f))).c_str());
        table += line;
      }
      table += "\n";
    };
    for (std::size_t s = 0; s < points.strategies.size(); ++s) {
      row(points.strategies[s], [&](std::size_t f) { return Samples(points.cells[p], s, f); });
    }
    for (std::size_t s = 0; s < points.strategies.size(); ++s) {
      for (std::size_t a = 0; a < s; ++a) {
        row(PairName(points, a, s),
            [&](std::size_t f) { return PairedSamples(points.cells[p], a, s, f).differences; });
      }
    }
  }
  return table;
}

OutputFolder CampaignOutputs(const CampaignFile& campaign, const std::vector<CellResult>& cells) {
  OutputFolder out;
  out.Add("cells.csv", CampaignCellsCsv(campaign, cells));
  out.Add("summary.json", CampaignSummaryJson(campaign, cells));
  const GridPoints points = GroupCells(campaign, cells);
  if (!points.strategies.empty()) {
    for (std::size_t i = 0; i < points.axes.size(); ++i) {
      if (campaign.axes[static_cast<std::size_t>(points.axes[i])].values.size() >= 2) {
        AddPlots(campaign, points, i, out);
      }
    }
  }
  return out;
}

}  // namespace foa::simulation
