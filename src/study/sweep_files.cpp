#include "segrheo/study/sweep_files.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include "segrheo/format.hpp"
#include "segrheo/io/gnuplot_plot.hpp"
#include "segrheo/io/text_file.hpp"
#include "segrheo/version.hpp"

namespace segrheo {

namespace {

// A CSV cell: quoted (quotes doubled) when it holds a comma, a quote or a blank at an end;
// control characters are dropped, so that a message cannot break the row.
std::string csv_cell(const std::string& text) {
  std::string s;
  for (const char ch : text)
    if (static_cast<unsigned char>(ch) >= 0x20 && ch != 0x7f) s += ch;
  const bool quote = s.find_first_of(",\"") != std::string::npos ||
                     (!s.empty() && (s.front() == ' ' || s.back() == ' '));
  if (!quote) return s;
  std::string out = "\"";
  for (const char ch : s) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}

// The summary keys of the points in first-seen order, with the item that first had each.
std::vector<SummaryItem> summary_columns(const SweepReport& report) {
  std::vector<SummaryItem> columns;
  for (const auto& p : report.points)
    for (const auto& item : p.summary)
      if (std::none_of(columns.begin(), columns.end(),
                       [&](const SummaryItem& c) { return c.key == item.key; }))
        columns.push_back(item);
  return columns;
}

const SummaryItem* find_item(const SweepPointResult& p, const std::string& key) {
  for (const auto& item : p.summary)
    if (item.key == key) return &item;
  return nullptr;
}

bool as_number(const std::string& text, double& value) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return ec == std::errc() && ptr == end && std::isfinite(value);
}

}  // namespace

std::string sweep_plan_yaml(const SweepRecord& record, std::size_t points) {
  YAML::Emitter e;
  e << YAML::BeginMap;
  e << YAML::Key << "case" << YAML::Value << YAML::DoubleQuoted << record.case_path;
  e << YAML::Key << "settings" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const auto& o : record.settings) e << YAML::DoubleQuoted << o.text();
  e << YAML::EndSeq;
  e << YAML::Key << "zip" << YAML::Value << record.plan.zip;
  e << YAML::Key << "axes" << YAML::Value << YAML::BeginSeq;
  for (const auto& axis : record.plan.axes) {
    e << YAML::BeginMap << YAML::Key << "key" << YAML::Value << axis.key;
    e << YAML::Key << "values" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (const auto& v : axis.values) e << YAML::DoubleQuoted << v;
    e << YAML::EndSeq << YAML::EndMap;
  }
  e << YAML::EndSeq;
  e << YAML::Key << "points" << YAML::Value << points;
  e << YAML::EndMap;
  return std::string(
             "# segrheo sweep plan: the case, the values set under every point, and the swept "
             "keys\n# (points/pNNNN in the order of the product, the last axis fastest; run "
             "again, the same plan resumes)\n") +
         e.c_str() + "\n";
}

SweepRecord read_sweep_plan(const std::string& path) {
  const auto bad = [&](const std::string& what) {
    return std::runtime_error(path + ": not a sweep plan written by segrheo sweep (" + what + ")");
  };
  YAML::Node root;
  try {
    root = YAML::Load(read_text_file(path));
  } catch (const YAML::Exception& e) {
    throw bad(e.msg);
  }
  if (!root.IsMap() || !root["case"].IsScalar() || !root["axes"].IsSequence())
    throw bad("no case or axes");
  SweepRecord r;
  try {
    r.case_path = root["case"].as<std::string>();
    if (root["settings"].IsSequence())
      for (const auto& s : root["settings"])
        r.settings.push_back(parse_case_override(s.as<std::string>()));
    r.plan.zip = root["zip"].IsDefined() && root["zip"].as<bool>();
    for (const auto& a : root["axes"]) {
      SweepAxis axis;
      axis.key = a["key"].as<std::string>();
      for (const auto& v : a["values"]) axis.values.push_back(v.as<std::string>());
      r.plan.axes.push_back(std::move(axis));
    }
  } catch (const std::exception& e) {
    throw bad(e.what());
  }
  return r;
}

std::string sweep_csv(const SweepReport& report, const std::string& case_path) {
  const auto columns = summary_columns(report);
  std::size_t missing = 0;
  for (const auto& p : report.points) missing += p.status == "missing" ? 1 : 0;
  std::ostringstream o;
  o << "# segrheo sweep of " << case_path << ": " << report.points.size() << " points ("
    << report.ok << " ok, " << report.invalid << " invalid, " << report.failed << " failed";
  if (missing > 0) o << ", " << missing << " missing";
  o << "); written by " << provenance() << "\n"
    << "# point: the point's directory under points/\n";
  for (const auto& key : report.axis_keys)
    o << "# " << key << ": the swept value, in the case file's unit (docs/case-format.md)\n";
  o << "# status: ok | invalid (the case refused the point's values) | failed (the run failed)"
    << (missing > 0 ? " | missing (no result yet)" : "") << "\n";
  for (const auto& c : columns) o << "# " << c.key << ": [" << c.unit << "] " << c.meaning << "\n";
  o << "# error: why the point is not ok\n";
  o << "point";
  for (const auto& key : report.axis_keys) o << "," << csv_cell(key);
  o << ",status";
  for (const auto& c : columns) o << "," << c.key;
  o << ",error\n";
  for (const auto& p : report.points) {
    o << p.point.name;
    for (const auto& s : p.point.settings) o << "," << csv_cell(s.value);
    o << "," << p.status;
    for (const auto& c : columns) {
      o << ",";
      if (const SummaryItem* item = find_item(p, c.key)) o << fmt_g(item->value, 10);
    }
    o << "," << csv_cell(p.error) << "\n";
  }
  return o.str();
}

std::string sweep_plot_script(const SweepReport& report, const std::vector<std::string>& quantities,
                              const std::string& title) {
  if (report.axis_keys.empty() || report.points.empty()) return {};
  std::vector<double> x(report.points.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!as_number(report.points[i].point.settings.front().value, x[i])) return {};
  const auto columns = summary_columns(report);
  std::vector<SummaryItem> shown;
  for (const auto& q : quantities)
    for (const auto& c : columns)
      if (c.key == q) shown.push_back(c);
  if (shown.empty()) return {};

  // One curve per combination of the other axes' values (one curve when they are zipped).
  std::vector<std::string> group_names;
  std::vector<std::vector<std::size_t>> groups;
  for (std::size_t i = 0; i < report.points.size(); ++i) {
    std::string name;
    const auto& settings = report.points[i].point.settings;
    if (!report.zip)
      for (std::size_t a = 1; a < settings.size(); ++a)
        name += (a > 1 ? ", " : "") + settings[a].text();
    const auto at = std::find(group_names.begin(), group_names.end(), name);
    if (at == group_names.end()) {
      group_names.push_back(name);
      groups.push_back({i});
    } else {
      groups[static_cast<std::size_t>(at - group_names.begin())].push_back(i);
    }
  }
  for (auto& g : groups)
    std::stable_sort(g.begin(), g.end(), [&](std::size_t a, std::size_t b) { return x[a] < x[b]; });

  std::ostringstream s;
  s << "# gnuplot script written by segrheo: run `gnuplot sweep.gp` in this directory (the data\n"
    << "# are inline, from sweep.csv; a point that is not ok is NaN and left out).\n"
    << "set terminal pngcairo size 720,540 enhanced font 'Sans,11'\n"
    << "set grid\n"
    << "set key outside bottom center horizontal noenhanced\n"
    << "set title " << gnuplot_quoted(title) << " noenhanced\n"
    << "set xlabel " << gnuplot_quoted(report.axis_keys.front()) << " noenhanced\n";
  for (std::size_t q = 0; q < shown.size(); ++q) {
    s << "$q" << q << " << EOD\n";
    for (std::size_t g = 0; g < groups.size(); ++g) {
      if (g > 0) s << "\n\n";
      for (const std::size_t i : groups[g]) {
        const SummaryItem* item = find_item(report.points[i], shown[q].key);
        s << fmt_g(x[i], 10) << " "
          << (item != nullptr && report.points[i].status == "ok" ? fmt_g(item->value, 10)
                                                                 : std::string("NaN"))
          << "\n";
      }
    }
    s << "EOD\n"
      << "set output " << gnuplot_quoted("sweep_" + shown[q].key + ".png") << "\n"
      << "set ylabel " << gnuplot_quoted(shown[q].key + " [" + shown[q].unit + "]")
      << " noenhanced\n"
      << "plot ";
    for (std::size_t g = 0; g < groups.size(); ++g) {
      s << (g > 0 ? ", " : "") << "$q" << q << " index " << g
        << " using 1:2 with linespoints lw 2 pt 7 title "
        << gnuplot_quoted(group_names[g].empty() ? shown[q].key : group_names[g]);
    }
    s << "\n";
  }
  s << "unset output\n";
  return s.str();
}

std::string job_array_script(const std::string& case_path, std::size_t points) {
  std::ostringstream s;
  // sbatch reads #SBATCH lines up to the first command; comments may come first.
  s << "#!/usr/bin/env bash\n"
    << "# segrheo sweep of " << case_path << ": " << points
    << " points, one Slurm array task each. Submit from this directory:\n"
    << "#   sbatch job_array.sh\n"
    << "# (or here, one after the other: for i in $(seq 0 " << points - 1
    << "); do SLURM_ARRAY_TASK_ID=$i bash job_array.sh; done)\n"
    << "# then gather the results into sweep.csv: segrheo sweep --collect <this directory>\n"
    << "# SEGRHEO names the program when it is not `segrheo` on PATH.\n"
    << "#SBATCH --job-name=segrheo-sweep\n"
    << "#SBATCH --array=0-" << points - 1 << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=1\n"
    << "set -euo pipefail\n"
    << "cd \"${SLURM_SUBMIT_DIR:-$(dirname \"$0\")}\"\n"
    << "point=$(printf 'p%04d' \"$SLURM_ARRAY_TASK_ID\")\n"
    << "exec \"${SEGRHEO:-segrheo}\" run \"cases/$point.yaml\" --no-plot\n";
  return s.str();
}

}  // namespace segrheo
