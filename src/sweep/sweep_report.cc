#include "src/sweep/sweep_report.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "src/base/csv.h"
#include "src/base/files.h"
#include "src/base/markup_escape.h"
#include "src/base/number_format.h"
#include "src/sim/metrics.h"
#include "src/sim/trajectory.h"

namespace safetrack {
namespace {

using Json = nlohmann::ordered_json;

// A metric's statistics by name, in the columns' order: every metric's,
// then for counts (collisions, clipped steps) the share of seeds at zero
// with its Wilson interval.
std::vector<std::pair<std::string, double>> NamedStats(
    const SampleStats& s, const std::string& metric) {
  std::vector<std::pair<std::string, double>> out = {{"mean", s.mean},
                                                     {"std", s.std},
                                                     {"min", s.min},
                                                     {"max", s.max},
                                                     {"ci95_low", s.ci95_low},
                                                     {"ci95_high", s.ci95_high},
                                                     {"median", s.median},
                                                     {"q1", s.q1},
                                                     {"q3", s.q3}};
  const MetricField* field = FindMetricField(metric);
  if (field != nullptr && field->integer) {
    out.push_back({"zero_share", s.zero_share});
    out.push_back({"zero_ci95_low", s.zero_ci95_low});
    out.push_back({"zero_ci95_high", s.zero_ci95_high});
  }
  return out;
}

std::vector<std::pair<std::string, double>> NamedPaired(const PairedStats& p) {
  return {{"diff_mean", p.mean_diff},
          {"diff_ci95_low", p.ci95_low},
          {"diff_ci95_high", p.ci95_high},
          {"wilcoxon_p", p.wilcoxon_p}};
}

std::string Cell(double value) {
  return std::isfinite(value) ? FormatDouble(value) : "";
}

Json JsonNumber(double value) {
  return std::isfinite(value) ? Json(value) : Json(nullptr);
}

// A summary table's cell of one metric: the mean and its 95% interval, or
// the median and its quartiles, and the half-width of that interval.
struct TableCell {
  double centre = NAN, low = NAN, high = NAN, half = NAN;
};
TableCell CellOf(const SampleStats& s, TableStatistic statistic) {
  if (statistic == TableStatistic::kMedian) {
    return {s.median, s.q1, s.q3, (s.q3 - s.q1) / 2};
  }
  return {s.mean, s.ci95_low, s.ci95_high, s.ci95_high - s.mean};
}

// The decimals a column of "mean ± half-width" (or "median [Q1, Q3]")
// cells is written with, one for the whole column: two significant digits
// of its smallest half-width (where no cell has an interval: none for whole
// numbers, else four significant digits of its smallest centre's
// magnitude).
int ColumnDecimals(const std::vector<TableCell>& cells) {
  double smallest_half = INFINITY, smallest_mean = INFINITY;
  bool whole = true;  // every centre a whole number (counts)
  for (const TableCell& cell : cells) {
    if (!std::isfinite(cell.centre)) continue;
    whole = whole && cell.centre == std::round(cell.centre);
    const double half = cell.half;
    if (std::isfinite(half) && half > 0.0) {
      smallest_half = std::min(smallest_half, half);
    }
    if (cell.centre != 0.0) {
      smallest_mean = std::min(smallest_mean, std::abs(cell.centre));
    }
  }
  int decimals = whole ? 0 : 4;
  if (std::isfinite(smallest_half)) {
    decimals = 1 - static_cast<int>(std::floor(std::log10(smallest_half)));
  } else if (std::isfinite(smallest_mean)) {
    decimals = 3 - static_cast<int>(std::floor(std::log10(smallest_mean)));
  }
  return std::max(0, std::min(decimals, 9));
}

// Whether a metric counts events (collisions, clipped steps): its share of
// seeds at zero is summarized too.
bool IsCount(const std::string& metric) {
  const MetricField* field = FindMetricField(metric);
  return field != nullptr && field->integer;
}

// The share of seeds at zero and its Wilson interval in percent, "95% (86–98%)"
// with `percent` and `dash` as the format spells them; "" when undefined.
// Whole percents up to 200 seeds, tenths beyond.
std::string ZeroShareText(const SampleStats& s, const std::string& percent,
                          const std::string& dash) {
  if (!std::isfinite(s.zero_share)) return "";
  const int decimals = s.count > 200 ? 1 : 0;
  char share[32], low[32], high[32];
  std::snprintf(share, sizeof share, "%.*f", decimals, 100.0 * s.zero_share);
  std::snprintf(low, sizeof low, "%.*f", decimals, 100.0 * s.zero_ci95_low);
  std::snprintf(high, sizeof high, "%.*f", decimals, 100.0 * s.zero_ci95_high);
  return std::string(share) + percent + " (" + low + dash + high + percent +
         ")";
}

// A case's timing jobs, "2", or "1-2" when its runs were measured under
// different loads; "" when unknown.
std::string TimingJobsText(const CaseSummary& entry) {
  if (entry.timing_jobs_max == 0) return "";
  if (entry.timing_jobs_min == entry.timing_jobs_max) {
    return std::to_string(entry.timing_jobs_max);
  }
  return std::to_string(entry.timing_jobs_min) + "-" +
         std::to_string(entry.timing_jobs_max);
}

// A metric's column of cells, one per case of the summary.
std::vector<TableCell> ColumnCells(const std::vector<CaseSummary>& summary,
                                   std::size_t metric,
                                   TableStatistic statistic) {
  std::vector<TableCell> cells;
  for (const CaseSummary& entry : summary) {
    cells.push_back(CellOf(entry.stats[metric], statistic));
  }
  return cells;
}

// "mean ± half-width" to the column's decimals, the mean alone without an
// interval; a median's cell "median [Q1, Q3]", the median alone when the
// quartiles coincide with it. `pm` and the brackets as the format spells
// them.
std::string CellText(const TableCell& cell, TableStatistic statistic,
                     int decimals, const std::string& pm = " ± ",
                     const std::string& open = " [",
                     const std::string& close = "]") {
  if (!std::isfinite(cell.centre)) return "n/a";
  char text[160];
  if (!std::isfinite(cell.half) || cell.half <= 0.0) {
    std::snprintf(text, sizeof text, "%.*f", decimals, cell.centre);
    return text;
  }
  if (statistic == TableStatistic::kMedian) {
    std::snprintf(text, sizeof text, "%.*f%s%.*f, %.*f%s", decimals,
                  cell.centre, open.c_str(), decimals, cell.low, decimals,
                  cell.high, close.c_str());
    return text;
  }
  std::snprintf(text, sizeof text, "%.*f%s%.*f", decimals, cell.centre,
                pm.c_str(), decimals, cell.half);
  return text;
}

}  // namespace

std::string CsvField(const std::string& text) {
  // A spreadsheet reads a cell that starts with = + - @ (or a tab or
  // carriage return before them) as a formula: such text gets a leading
  // apostrophe, which spreadsheets show as text.
  const bool formula =
      !text.empty() && std::strchr("=+-@\t\r", text.front()) != nullptr;
  const std::string cell = formula ? "'" + text : text;
  if (cell.find_first_of(",\"\r\n") == std::string::npos) return cell;
  std::string out = "\"";
  for (const char c : cell) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::vector<CaseSummary> Summarize(const SweepPlan& plan,
                                   const std::vector<RunRecord>& records) {
  std::vector<std::vector<std::vector<double>>> values(
      plan.cases.size(), std::vector<std::vector<double>>(plan.metrics.size()));
  std::vector<const MetricField*> fields;
  for (const std::string& name : plan.metrics) {
    fields.push_back(FindMetricField(name));
  }
  std::vector<std::pair<int, int>> timing_jobs(plan.cases.size(), {0, 0});
  for (const RunRecord& record : records) {
    auto& per_case = values[plan.case_of(record.run)];
    if (record.timing_jobs > 0) {
      auto& [least, most] = timing_jobs[plan.case_of(record.run)];
      least =
          least == 0 ? record.timing_jobs : std::min(least, record.timing_jobs);
      most = std::max(most, record.timing_jobs);
    }
    for (std::size_t m = 0; m < fields.size(); ++m) {
      per_case[m].push_back(
          fields[m] == nullptr ? NAN : fields[m]->get(record.metrics));
    }
  }
  // Each case's values by seed, for the paired comparison.
  const std::size_t baseline = plan.BaselineIndex();
  std::vector<std::map<std::uint64_t, std::vector<double>>> by_seed(
      plan.cases.size());
  if (baseline < plan.cases.size()) {
    for (const RunRecord& record : records) {
      std::vector<double>& row = by_seed[plan.case_of(record.run)][record.seed];
      for (const MetricField* field : fields) {
        row.push_back(field == nullptr ? NAN : field->get(record.metrics));
      }
    }
  }
  std::vector<CaseSummary> summary;
  for (std::size_t c = 0; c < plan.cases.size(); ++c) {
    if (values[c].empty() || values[c][0].empty()) continue;
    CaseSummary entry;
    entry.case_index = c;
    entry.runs = values[c][0].size();
    entry.timing_jobs_min = timing_jobs[c].first;
    entry.timing_jobs_max = timing_jobs[c].second;
    for (const std::vector<double>& metric : values[c]) {
      entry.stats.push_back(ComputeStats(metric));
    }
    if (baseline < plan.cases.size() && c != baseline) {
      for (std::size_t m = 0; m < fields.size(); ++m) {
        std::vector<double> differences;
        for (const auto& [seed, row] : by_seed[c]) {
          const auto base = by_seed[baseline].find(seed);
          if (base == by_seed[baseline].end()) continue;
          differences.push_back(row[m] - base->second[m]);
        }
        entry.paired.push_back(ComparePaired(differences));
      }
    }
    summary.push_back(std::move(entry));
  }
  return summary;
}

// The plan's column names (a header's) or a case's values, each after a
// comma.
std::string ColumnCells(const std::vector<std::string>& cells) {
  std::string out;
  for (const std::string& cell : cells) out += "," + CsvField(cell);
  return out;
}

// A column's value in JSON: a number when it reads as one, else its text.
Json ColumnJson(const std::string& text) {
  double value = 0.0;
  if (ParseCsvNumber(text, &value) && std::isfinite(value)) return Json(value);
  return Json(text);
}

// Every metric, then the run's controller and noise, as metrics.json orders
// them.
std::string FormatRunsCsv(const SweepPlan& plan,
                          const std::vector<RunRecord>& records) {
  const std::vector<MetricField>& fields = MetricFields();
  std::string out = "case" + ColumnCells(plan.column_names) + ",seed";
  if (!records.empty()) {
    for (const MetricField& field : fields) out += "," + field.name;
    out += ",controller,noise";
    if (plan.measure_time) out += ",timing_jobs";
  }
  out += "\n";
  for (const RunRecord& record : records) {
    const std::size_t case_index = plan.case_of(record.run);
    out += CsvField(record.case_name) +
           (case_index < plan.cases.size()
                ? ColumnCells(plan.cases[case_index].columns)
                : std::string()) +
           "," + std::to_string(record.seed);
    for (const MetricField& field : fields) {
      const double value = field.get(record.metrics);
      out += ",";
      if (field.integer) {
        out += std::to_string(static_cast<std::int64_t>(value));
      } else {
        out += Cell(value);
      }
    }
    out += "," + CsvField(record.metrics.controller) + "," +
           CsvField(record.metrics.noise);
    if (plan.measure_time) {
      out += "," + (record.timing_jobs > 0 ? std::to_string(record.timing_jobs)
                                           : std::string());
    }
    out += "\n";
  }
  return out;
}

std::string FormatSummaryCsv(const SweepPlan& plan,
                             const std::vector<CaseSummary>& summary) {
  const bool reported = !plan.reported_metric.empty();
  const bool paired = plan.BaselineIndex() < plan.cases.size();
  std::string out = "case" + ColumnCells(plan.column_names) + ",runs";
  for (const std::string& metric : plan.metrics) {
    for (const auto& [stat, value] : NamedStats(SampleStats(), metric)) {
      out += "," + metric + "_" + stat;
    }
    if (paired) {
      for (const auto& [stat, value] : NamedPaired(PairedStats())) {
        out += "," + metric + "_" + stat;
      }
    }
  }
  if (reported) out += ",reported";
  if (plan.measure_time) out += ",timing_jobs";
  out += "\n";
  for (const CaseSummary& entry : summary) {
    out += CsvField(plan.cases[entry.case_index].name) +
           ColumnCells(plan.cases[entry.case_index].columns) + "," +
           std::to_string(entry.runs);
    for (std::size_t m = 0; m < entry.stats.size(); ++m) {
      for (const auto& [stat, value] :
           NamedStats(entry.stats[m], plan.metrics[m])) {
        out += "," + Cell(value);
      }
      if (paired) {
        const PairedStats none;  // the baseline against itself: empty
        for (const auto& [stat, value] :
             NamedPaired(m < entry.paired.size() ? entry.paired[m] : none)) {
          out += "," + Cell(value);
        }
      }
    }
    if (reported) out += "," + Cell(plan.cases[entry.case_index].reported);
    if (plan.measure_time) out += "," + TimingJobsText(entry);
    out += "\n";
  }
  return out;
}

std::string FormatSummaryJson(const SweepPlan& plan,
                              const std::vector<CaseSummary>& summary) {
  Json json;
  json["sweep"] = plan.name;
  json["plan_hash"] = HashText(PlanHash(plan));
  json["notes"] = plan.notes;
  json["seeds"] = plan.seeds.size();
  json["reported_metric"] =
      plan.reported_metric.empty() ? Json(nullptr) : Json(plan.reported_metric);
  json["baseline"] =
      plan.baseline.empty() ? Json(nullptr) : Json(plan.baseline);
  Json cases = Json::array();
  for (const CaseSummary& entry : summary) {
    Json row;
    row["case"] = plan.cases[entry.case_index].name;
    if (!plan.column_names.empty()) {
      Json columns = Json::object();
      for (std::size_t k = 0; k < plan.column_names.size(); ++k) {
        columns[plan.column_names[k]] =
            ColumnJson(plan.cases[entry.case_index].columns[k]);
      }
      row["columns"] = columns;
    }
    row["runs"] = entry.runs;
    row["reported"] = JsonNumber(plan.cases[entry.case_index].reported);
    if (plan.measure_time) {
      row["timing_jobs"] = entry.timing_jobs_max > 0
                               ? Json({{"min", entry.timing_jobs_min},
                                       {"max", entry.timing_jobs_max}})
                               : Json(nullptr);
    }
    Json metrics;
    for (std::size_t m = 0; m < plan.metrics.size(); ++m) {
      Json stats;
      for (const auto& [stat, value] :
           NamedStats(entry.stats[m], plan.metrics[m])) {
        stats[stat] = JsonNumber(value);
      }
      if (m < entry.paired.size()) {
        Json paired;
        paired["pairs"] = entry.paired[m].count;
        for (const auto& [stat, value] : NamedPaired(entry.paired[m])) {
          paired[stat] = JsonNumber(value);
        }
        stats["vs_baseline"] = paired;
      }
      metrics[plan.metrics[m]] = stats;
    }
    row["metrics"] = metrics;
    cases.push_back(row);
  }
  json["cases"] = cases;
  return json.dump(2) + "\n";
}

TextTable SummaryTable(const SweepPlan& plan,
                       const std::vector<CaseSummary>& summary) {
  TextTable table;
  auto column = [&](const std::string& header, bool numeric) {
    table.header.push_back(header);
    table.numeric.push_back(numeric);
  };
  column("case", false);
  for (const std::string& name : plan.column_names) column(name, false);
  table.text_columns = table.header.size();
  column("runs", true);
  const TableStatistic statistic = plan.table_statistic;
  std::vector<int> decimals;
  for (std::size_t m = 0; m < plan.metrics.size(); ++m) {
    decimals.push_back(ColumnDecimals(ColumnCells(summary, m, statistic)));
  }
  for (const std::string& metric : plan.metrics) {
    column(metric, true);
    if (metric == plan.reported_metric) column("reported", true);
    if (IsCount(metric)) column(metric + " = 0", true);
  }
  for (const CaseSummary& entry : summary) {
    const SweepCase& c = plan.cases[entry.case_index];
    std::vector<std::string> row = {c.name};
    row.insert(row.end(), c.columns.begin(), c.columns.end());
    row.push_back(std::to_string(entry.runs));
    for (std::size_t m = 0; m < plan.metrics.size(); ++m) {
      row.push_back(
          CellText(CellOf(entry.stats[m], statistic), statistic, decimals[m]));
      if (plan.metrics[m] == plan.reported_metric) {
        row.push_back(std::isfinite(c.reported) ? FormatDouble(c.reported)
                                                : std::string());
      }
      if (IsCount(plan.metrics[m])) {
        row.push_back(ZeroShareText(entry.stats[m], "%", "–"));
      }
    }
    table.rows.push_back(std::move(row));
  }
  return table;
}

TextTable PairedTable(const SweepPlan& plan,
                      const std::vector<CaseSummary>& summary) {
  TextTable table;
  table.header = {"case", "pairs"};
  table.numeric = {false, true};
  table.text_columns = 1;
  for (const std::string& metric : plan.metrics) {
    table.header.insert(table.header.end(), {metric, "p"});
    table.numeric.insert(table.numeric.end(), {true, true});
  }
  if (plan.BaselineIndex() >= plan.cases.size()) return table;
  // The differences to the precision of their metric's column.
  std::vector<int> decimals;
  for (std::size_t m = 0; m < plan.metrics.size(); ++m) {
    decimals.push_back(
        ColumnDecimals(ColumnCells(summary, m, TableStatistic::kMean)));
  }
  for (const CaseSummary& entry : summary) {
    if (entry.paired.empty()) continue;
    std::vector<std::string> row = {plan.cases[entry.case_index].name,
                                    std::to_string(entry.paired[0].count)};
    for (std::size_t m = 0; m < entry.paired.size(); ++m) {
      const PairedStats& p = entry.paired[m];
      const TableCell difference{p.mean_diff, p.ci95_low, p.ci95_high,
                                 p.ci95_high - p.mean_diff};
      row.push_back(CellText(difference, TableStatistic::kMean, decimals[m]));
      row.push_back(std::isfinite(p.wilcoxon_p)
                        ? FormatSignificant(p.wilcoxon_p, 2)
                        : std::string("n/a"));
    }
    table.rows.push_back(std::move(row));
  }
  return table;
}

std::string SummaryTableCaption(TableStatistic statistic) {
  if (statistic == TableStatistic::kMedian) {
    return "each cell is the median over seeds [the first quartile, the "
           "third quartile].";
  }
  return "each cell is the mean over seeds ± the half-width of its 95% "
         "confidence interval.";
}

std::string PairedTableCaption(const SweepPlan& plan) {
  return "Against the baseline " + plan.baseline +
         " on the seeds both ran: the mean difference ± the half-width of "
         "its paired 95% confidence interval, and Wilcoxon's signed-rank "
         "p-value.";
}

namespace {

// The fewest and the most runs measuring at once over the summary's cases;
// 0 when the records do not say.
struct TimingJobsRange {
  int least = 0, most = 0;
};
TimingJobsRange TimingJobsOf(const std::vector<CaseSummary>& summary) {
  TimingJobsRange range;
  for (const CaseSummary& entry : summary) {
    if (entry.timing_jobs_max == 0) continue;
    range.least = range.least == 0
                      ? entry.timing_jobs_min
                      : std::min(range.least, entry.timing_jobs_min);
    range.most = std::max(range.most, entry.timing_jobs_max);
  }
  return range;
}

}  // namespace

std::string TimingLoad(const std::vector<CaseSummary>& summary) {
  const TimingJobsRange jobs = TimingJobsOf(summary);
  if (jobs.most == 0) return "";
  if (jobs.most == 1) return "one run at a time";
  return (jobs.least == jobs.most ? std::to_string(jobs.most)
                                  : std::to_string(jobs.least) + " to " +
                                        std::to_string(jobs.most)) +
         " runs at once";
}

std::string TimingNote(const std::vector<CaseSummary>& summary) {
  const TimingJobsRange jobs = TimingJobsOf(summary);
  if (jobs.most == 0) return "Solve times: measured under an unknown load.";
  if (jobs.most == 1) {
    return "Solve times: measured one run at a time (--timing-jobs 1).";
  }
  return "Solve times: measured with " + TimingLoad(summary) +
         ", which can slow each other's clocks; "
         "--timing-jobs 1 measures one run at a time.";
}

namespace {

// A table in Markdown: the sweep file's text escaped, numbers right-aligned.
std::string MarkdownTextTable(const TextTable& table) {
  auto cell = [&](const std::string& text, std::size_t column) {
    return " " + (column < table.text_columns ? EscapeMarkdown(text) : text) +
           " |";
  };
  std::string out = "|", rule = "\n|";
  for (std::size_t k = 0; k < table.header.size(); ++k) {
    out += cell(table.header[k], k);
    rule += table.numeric[k] ? "---:|" : "---|";
  }
  out += rule + "\n";
  for (const std::vector<std::string>& row : table.rows) {
    out += "|";
    for (std::size_t k = 0; k < row.size(); ++k) out += cell(row[k], k);
    out += "\n";
  }
  return out;
}

}  // namespace

std::string FormatSummaryMarkdown(const SweepPlan& plan,
                                  const std::vector<CaseSummary>& summary) {
  std::size_t runs = 0;
  for (const CaseSummary& entry : summary) runs += entry.runs;
  std::string out = "Sweep " + EscapeMarkdown(plan.name) + ": " +
                    std::to_string(summary.size()) + " cases, " +
                    std::to_string(runs) + " runs; " +
                    SummaryTableCaption(plan.table_statistic) + "\n";
  if (!plan.notes.empty()) out += "\n" + EscapeMarkdown(plan.notes) + "\n";
  out += "\n" + MarkdownTextTable(SummaryTable(plan, summary));
  if (plan.measure_time) out += "\n" + TimingNote(summary) + "\n";
  if (plan.BaselineIndex() < plan.cases.size()) {
    SweepPlan escaped = plan;
    escaped.baseline = EscapeMarkdown(plan.baseline);
    out += "\n" + PairedTableCaption(escaped) + "\n\n" +
           MarkdownTextTable(PairedTable(plan, summary));
  }
  return out;
}

namespace {

// Text for a LaTeX table cell: the characters TeX gives a meaning escaped.
std::string EscapeLatex(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '\\':
        out += "\\textbackslash{}";
        break;
      case '{':
      case '}':
      case '_':
      case '&':
      case '%':
      case '$':
      case '#':
        out += '\\';
        out += c;
        break;
      case '^':
        out += "\\^{}";
        break;
      case '~':
        out += "\\~{}";
        break;
      case '\n':
      case '\r':
      case '\t':
        out += ' ';
        break;
      default:
        out += c;
    }
  }
  return out;
}

// Whether a metric's best value is its smallest (+1), its largest (-1), or
// neither (0: counts of solver outcomes, steps).
int BetterDirection(const std::string& metric) {
  if (metric == "min_clearance") return -1;
  if (metric == "steps" || metric.rfind("status_", 0) == 0) return 0;
  return +1;
}

}  // namespace

std::string FormatSummaryLatex(const SweepPlan& plan,
                               const std::vector<CaseSummary>& summary) {
  std::size_t runs = 0;
  for (const CaseSummary& entry : summary) runs += entry.runs;
  const bool reported = !plan.reported_metric.empty();
  const TableStatistic statistic = plan.table_statistic;
  const bool median = statistic == TableStatistic::kMedian;
  std::string out =
      "% Sweep " + EscapeLatex(plan.name) + ": " +
      std::to_string(summary.size()) + " cases, " + std::to_string(runs) +
      " runs (written by safetrack sweep). Each cell is the " +
      (median ? "median over seeds\n% [the first quartile, the third "
                "quartile]; the best median"
              : "mean over seeds\n% +- the half-width of its 95% confidence "
                "interval; the best mean") +
      " of a column in bold.\n% Needs \\usepackage{booktabs}.\n";
  std::string spec = "l";
  for (std::size_t k = 0; k < plan.column_names.size(); ++k) spec += "l";
  spec += "r";
  for (const std::string& metric : plan.metrics) {
    spec += "r";
    if (reported && metric == plan.reported_metric) spec += "r";
    if (IsCount(metric)) spec += "r";
  }
  out += "\\begin{tabular}{" + spec + "}\n\\toprule\ncase";
  for (const std::string& column : plan.column_names) {
    out += " & " + EscapeLatex(column);
  }
  out += " & runs";
  for (const std::string& metric : plan.metrics) {
    const std::string unit = MetricUnit(metric);
    out += " & " + EscapeLatex(metric) +
           (unit.empty() ? std::string() : " (" + EscapeLatex(unit) + ")");
    if (reported && metric == plan.reported_metric) out += " & reported";
    if (IsCount(metric)) out += " & " + EscapeLatex(metric) + " $= 0$";
  }
  out += " \\\\\n\\midrule\n";
  // Per metric: its decimals and its best mean (or median).
  std::vector<int> decimals;
  std::vector<double> best;
  for (std::size_t m = 0; m < plan.metrics.size(); ++m) {
    const std::vector<TableCell> cells = ColumnCells(summary, m, statistic);
    double value = NAN;
    const int direction = BetterDirection(plan.metrics[m]);
    for (const TableCell& cell : cells) {
      if (direction == 0 || !std::isfinite(cell.centre)) continue;
      if (std::isnan(value) || direction * cell.centre < direction * value) {
        value = cell.centre;
      }
    }
    decimals.push_back(ColumnDecimals(cells));
    best.push_back(summary.size() > 1 ? value : NAN);
  }
  for (const CaseSummary& entry : summary) {
    const SweepCase& c = plan.cases[entry.case_index];
    out += EscapeLatex(c.name);
    for (const std::string& value : c.columns)
      out += " & " + EscapeLatex(value);
    out += " & " + std::to_string(entry.runs);
    for (std::size_t m = 0; m < plan.metrics.size(); ++m) {
      const SampleStats& s = entry.stats[m];
      const TableCell centre_and_interval = CellOf(s, statistic);
      const std::string cell = CellText(centre_and_interval, statistic,
                                        decimals[m], " \\pm ", "\\;[", "]");
      if (cell == "n/a") {
        out += " & --";
      } else {
        // A minus sign, not a hyphen, in math mode either way.
        const bool bold =
            std::isfinite(best[m]) && centre_and_interval.centre == best[m];
        out += " & $" + (bold ? "\\mathbf{" + cell + "}" : cell) + "$";
      }
      if (reported && plan.metrics[m] == plan.reported_metric) {
        out += " & " + (std::isfinite(c.reported) ? FormatDouble(c.reported)
                                                  : std::string("--"));
      }
      if (IsCount(plan.metrics[m])) {
        const std::string share = ZeroShareText(s, "\\%", "--");
        out += " & " + (share.empty() ? std::string("--") : share);
      }
    }
    out += " \\\\\n";
  }
  out += "\\bottomrule\n\\end{tabular}\n";
  return out;
}

std::string WriteSweepOutputs(const std::string& folder, const SweepPlan& plan,
                              const std::vector<RunRecord>& records) {
  const std::filesystem::path out(folder);
  const std::vector<CaseSummary> summary = Summarize(plan, records);
  const std::string markdown = FormatSummaryMarkdown(plan, summary);
  WriteFileAtomically((out / "runs.csv").string(),
                      FormatRunsCsv(plan, records));
  WriteFileAtomically((out / "summary.csv").string(),
                      FormatSummaryCsv(plan, summary));
  WriteFileAtomically((out / "summary.json").string(),
                      FormatSummaryJson(plan, summary));
  WriteFileAtomically((out / "summary.md").string(), markdown);
  WriteFileAtomically((out / "summary.tex").string(),
                      FormatSummaryLatex(plan, summary));
  return markdown;
}

}  // namespace safetrack
