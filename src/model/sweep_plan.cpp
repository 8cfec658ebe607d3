#include "segrheo/model/sweep_plan.hpp"

#include <charconv>
#include <cstdio>
#include <set>
#include <stdexcept>

#include "segrheo/format.hpp"

namespace segrheo {

namespace {

std::vector<std::string> split_values(const std::string& text) {
  std::vector<std::string> out(1);
  int depth = 0;
  for (char ch : text) {
    if (ch == '[' || ch == '{') ++depth;
    if (ch == ']' || ch == '}') --depth;
    if (ch == ',' && depth == 0)
      out.emplace_back();
    else
      out.back() += ch;
  }
  for (auto& v : out) {
    const auto first = v.find_first_not_of(' ');
    const auto last = v.find_last_not_of(' ');
    v = first == std::string::npos ? std::string() : v.substr(first, last - first + 1);
  }
  return out;
}

bool parse_number(const std::string& text, double& value) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return ec == std::errc() && ptr == end;
}

// "LOW:HIGH:N" as N evenly spaced values, or nothing when the text is not of that form.
std::vector<std::string> range_values(const std::string& text) {
  const auto a = text.find(':');
  const auto b = a == std::string::npos ? a : text.find(':', a + 1);
  if (b == std::string::npos || text.find(':', b + 1) != std::string::npos) return {};
  double low = 0.0, high = 0.0, n = 0.0;
  if (!parse_number(text.substr(0, a), low) || !parse_number(text.substr(a + 1, b - a - 1), high) ||
      !parse_number(text.substr(b + 1), n))
    return {};
  if (n < 2 || n != static_cast<double>(static_cast<long>(n)) ||
      n > static_cast<double>(kMaxSweepPoints))
    throw std::invalid_argument("LOW:HIGH:N needs a whole N from 2 to " +
                                std::to_string(kMaxSweepPoints) + " (got '" + text + "')");
  std::vector<std::string> out;
  const long count = static_cast<long>(n);
  for (long i = 0; i < count; ++i) {
    // The ends exactly as given; between them LOW + i (HIGH - LOW) / (N - 1) to 12 digits, so
    // that 0.1:0.3:3 gives 0.2, not 0.19999999999999998.
    if (i == 0 || i + 1 == count) {
      out.push_back(round_trip_text(i == 0 ? low : high));
    } else {
      out.push_back(
          fmt_g(low + (high - low) * static_cast<double>(i) / static_cast<double>(count - 1), 12));
    }
  }
  return out;
}

std::string point_name(std::size_t index) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "p%04zu", index);
  return buffer;
}

}  // namespace

SweepAxis parse_sweep_axis(const std::string& argument) {
  // The key is checked as --set checks it; the values are checked when each point is read.
  const CaseOverride first = parse_case_override(argument);
  SweepAxis axis{first.key, range_values(first.value)};
  if (axis.values.empty()) axis.values = split_values(first.value);
  for (const auto& v : axis.values)
    if (v.empty()) throw std::invalid_argument("an empty value in '" + argument + "'");
  return axis;
}

std::vector<SweepPoint> sweep_points(const SweepPlan& plan) {
  if (plan.axes.empty()) throw std::invalid_argument("a sweep needs at least one --over KEY=...");
  std::set<std::string> keys;
  std::size_t count = plan.zip ? plan.axes.front().values.size() : 1;
  for (const auto& axis : plan.axes) {
    if (axis.values.empty()) throw std::invalid_argument("'" + axis.key + "' has no values");
    if (!keys.insert(axis.key).second)
      throw std::invalid_argument("'" + axis.key + "' is swept twice");
    if (plan.zip && axis.values.size() != count)
      throw std::invalid_argument("--zip needs lists of one length: '" + axis.key + "' has " +
                                  std::to_string(axis.values.size()) + " values, '" +
                                  plan.axes.front().key + "' " + std::to_string(count));
    if (!plan.zip) {
      if (axis.values.size() > kMaxSweepPoints / count)
        throw std::invalid_argument("more than " + std::to_string(kMaxSweepPoints) +
                                    " points: sweep fewer values");
      count *= axis.values.size();
    }
  }
  std::vector<SweepPoint> points(count);
  for (std::size_t p = 0; p < count; ++p) {
    points[p].name = point_name(p);
    std::size_t rest = p;
    std::vector<std::size_t> index(plan.axes.size());
    for (std::size_t a = plan.axes.size(); a-- > 0;) {
      const std::size_t n = plan.axes[a].values.size();
      index[a] = plan.zip ? p : rest % n;
      if (!plan.zip) rest /= n;
    }
    for (std::size_t a = 0; a < plan.axes.size(); ++a)
      points[p].settings.push_back({plan.axes[a].key, plan.axes[a].values[index[a]]});
  }
  return points;
}

}  // namespace segrheo
