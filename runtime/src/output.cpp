#include "beltc/runtime/output.hpp"

#include <cmath>
#include <numbers>

#include "beltc/runtime/format.hpp"

namespace beltc::rt {

void ColumnStatistics::add(double t, double value) {
  if (samples == 0) {
    min = max = value;
    firstTime = t;
  } else {
    min = value < min ? value : min;
    max = value > max ? value : max;
    integral += 0.5 * (value + lastValue) * (t - lastTime);
  }
  lastTime = t;
  lastValue = value;
  ++samples;
}

double ColumnStatistics::mean() const {
  const double span = lastTime - firstTime;
  return span > 0 ? integral / span : lastValue;
}

bool CsvWriter::open(const std::string& path, const std::vector<std::string>& header) {
  buffer_.clear();
  if (!file_.open(path)) return false;
  rawRow(header);
  return true;
}

void CsvWriter::rawRow(const std::vector<std::string>& cells) {
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i) buffer_ += ',';
    buffer_ += csvEscape(cells[i]);
  }
  buffer_ += '\n';
  if (buffer_.size() > (1 << 16)) flush();
}

void CsvWriter::row(const double* values, std::size_t count) {
  char text[32];
  for (std::size_t i = 0; i < count; ++i) {
    if (i) buffer_ += ',';
    const auto result = std::to_chars(text, text + sizeof text, values[i]);
    buffer_.append(text, result.ptr);
  }
  buffer_ += '\n';
  if (buffer_.size() > (1 << 16)) flush();
}

void CsvWriter::flush() {
  file_.write(buffer_);
  buffer_.clear();
}

bool CsvWriter::commit() {
  flush();
  return file_.commit();
}

std::string csvEscape(const std::string& cell) {
  if (cell.find_first_of(",\"\n") == std::string::npos) return cell;
  std::string quoted = "\"";
  for (const char c : cell) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

std::string decimalLabel(double value) {
  const double rounded = std::round(value * 1000) / 1000;
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", rounded);
  std::string label = text;
  while (label.back() == '0') label.pop_back();
  if (label.back() == '.') label.pop_back();
  return label;
}

std::string resultsName(std::string_view stem) {
  std::string name;
  bool leading = true;  // only dots so far
  for (const char c : stem) {
    leading = leading && c == '.';
    const bool safe = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '_' || c == '+' || c == '-' || (c == '.' && !leading);
    name += safe ? c : '_';
  }
  return name.empty() ? "drive" : name;
}

std::string speedLabel(double crankSpeed) {
  return decimalLabel(crankSpeed * 30 / std::numbers::pi);
}

std::string SummaryColumn::name() const {
  return element + "." + quantity + (statistic.empty() ? "" : "." + statistic);
}

SummaryColumn seriesColumn(const OutputColumn& column) {
  const std::size_t dot = column.name.find('.');
  SummaryColumn c;
  c.element = column.name.substr(0, dot);
  c.quantity = dot == std::string::npos ? std::string() : column.name.substr(dot + 1);
  c.unit = column.unit;
  return c;
}

std::vector<SummaryColumn> summaryColumns(const std::vector<OutputColumn>& columns) {
  std::vector<SummaryColumn> list;
  for (const OutputColumn& column : columns) {
    const SummaryColumn c = seriesColumn(column);
    const auto add = [&](const char* statistic) {
      list.push_back(c);
      list.back().statistic = statistic;
    };
    switch (column.statistic) {
      case Statistic::None:
        break;
      case Statistic::MinMeanMax:
        add("min");
        add("mean");
        add("max");
        break;
      case Statistic::MinMax:
        add("min");
        add("max");
        break;
      case Statistic::Irregularity:
        add("mean");
        list.push_back({c.element, c.quantity + "_irregularity", "", "%"});
        break;
      case Statistic::MeanAmplitude:
        add("mean");
        add("amplitude");
        break;
      case Statistic::Amplitude:
        add("amplitude");
        break;
      case Statistic::Fraction:
        add("fraction");
        list.back().unit = "%";
        break;
    }
  }
  return list;
}

std::vector<std::string> summaryHeader(const std::vector<OutputColumn>& columns) {
  std::vector<std::string> names = {"analysis", "speed [rpm]", "status"};
  for (const SummaryColumn& c : summaryColumns(columns))
    names.push_back(c.name() + " [" + c.unit + "]");
  return names;
}

std::vector<std::string> summaryCells(const std::vector<OutputColumn>& columns,
                                      const std::vector<ColumnStatistics>& statistics) {
  std::vector<std::string> cells;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    const ColumnStatistics& s = statistics[i];
    switch (columns[i].statistic) {
      case Statistic::None:
        break;
      case Statistic::MinMeanMax:
        cells.push_back(roundTrip(s.min));
        cells.push_back(roundTrip(s.mean()));
        cells.push_back(roundTrip(s.max));
        break;
      case Statistic::MinMax:
        cells.push_back(roundTrip(s.min));
        cells.push_back(roundTrip(s.max));
        break;
      case Statistic::Irregularity: {
        const double mean = s.mean();
        cells.push_back(roundTrip(mean));
        cells.push_back(roundTrip(mean != 0 ? 100 * (s.max - s.min) / mean : 0));
        break;
      }
      case Statistic::MeanAmplitude:
        cells.push_back(roundTrip(s.mean()));
        cells.push_back(roundTrip(0.5 * (s.max - s.min)));
        break;
      case Statistic::Amplitude:
        cells.push_back(roundTrip(0.5 * (s.max - s.min)));
        break;
      case Statistic::Fraction:
        cells.push_back(roundTrip(100 * s.mean()));
        break;
    }
  }
  return cells;
}

std::vector<std::string> emptySummaryCells(const std::vector<OutputColumn>& columns) {
  const std::size_t n = summaryHeader(columns).size() - 3;
  return std::vector<std::string>(n, "");
}

}  // namespace beltc::rt
