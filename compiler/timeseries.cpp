#include "compiler/timeseries.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <span>

#include "beltc/runtime/excitation.hpp"
#include "beltc/runtime/format.hpp"
#include "compiler/hash.hpp"
#include "compiler/property_reader.hpp"

namespace beltc {
namespace {

constexpr int kMaxCsvErrors = 10;
// One engine cycle sampled every 0.01 deg (four-stroke: 72 000 rows) is finer
// than any crank measurement: a series has at most 100 000 rows, a file at
// most 16 MB, a line at most 64 KB (a wide export of many channels).
constexpr std::uintmax_t kMaxCsvBytes = 16 << 20;
constexpr int kMaxCsvRows = 100000;
constexpr std::size_t kMaxCsvLineBytes = 64 << 10;
// Column names quoted in messages: at most this many characters each.
constexpr std::size_t kMaxQuotedName = 32;

// A column name as a message quotes it: printable, and short.
std::string excerpt(std::string_view text) {
  std::string out;
  std::size_t points = 0;
  for (std::size_t i = 0; i < text.size() && points < kMaxQuotedName; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 || c == 0x7f) {
      out += '?';
    } else {
      out += static_cast<char>(c);
    }
    if ((c & 0xC0) != 0x80) ++points;
  }
  // Never cut a multi-byte character in two.
  while (!out.empty() && (static_cast<unsigned char>(out.back()) & 0xC0) == 0x80) out.pop_back();
  if (!out.empty() && static_cast<unsigned char>(out.back()) >= 0xC0) out.pop_back();
  return out.size() < text.size() ? out + "..." : out;
}

struct Cell {
  std::string text;
  Location location;
};

struct CsvTable {
  std::vector<Cell> header;
  std::vector<std::vector<Cell>> rows;
};

std::string trim(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && (s[b] == ' ' || s[b] == '\t')) ++b;
  while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\t' || s[e - 1] == '\r')) --e;
  return std::string(s.substr(b, e - b));
}

// Splits one line at commas; double quotes protect commas inside a field.
std::vector<Cell> splitLine(std::string_view line, int file, int lineNumber) {
  std::vector<Cell> cells;
  std::size_t i = 0;
  while (true) {
    Cell cell;
    std::size_t start = i;
    while (start < line.size() && (line[start] == ' ' || line[start] == '\t')) ++start;
    std::string raw;
    i = start;
    bool quoted = false;
    while (i < line.size() && (quoted || line[i] != ',')) {
      if (line[i] == '"')
        quoted = !quoted;
      else
        raw += line[i];
      ++i;
    }
    cell.text = trim(raw);
    cell.location = {file, lineNumber, static_cast<int>(start) + 1,
                     std::max(1, static_cast<int>(i - start))};
    cells.push_back(std::move(cell));
    if (i >= line.size()) break;
    ++i;  // the comma
  }
  return cells;
}

// Reads the table; blank lines and lines starting with '#' are skipped.
CsvTable parseCsv(const SourceFile& source, int file) {
  CsvTable table;
  bool haveHeader = false;
  for (int line = 1; line <= source.lineCount(); ++line) {
    std::string_view text = source.lineText(line);
    // A byte-order mark (spreadsheets write one) is not part of the first cell.
    if (line == 1 && text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
    const std::string content = trim(text);
    if (content.empty() || content[0] == '#') continue;
    std::vector<Cell> cells = splitLine(text, file, line);
    if (!haveHeader) {
      table.header = std::move(cells);
      haveHeader = true;
    } else {
      table.rows.push_back(std::move(cells));
    }
  }
  return table;
}

// "time [s]" -> "s"; empty when the header has no unit in brackets.
std::string unitInBrackets(const std::string& header) {
  const std::size_t open = header.rfind('[');
  const std::size_t close = header.rfind(']');
  if (open == std::string::npos || close == std::string::npos || close < open) return {};
  return trim(std::string_view(header).substr(open + 1, close - open - 1));
}

struct ColumnRequest {
  std::string key;  // the property: time, crank_angle, angle, speed
  std::string column;
  Location location;  // of the property value in the drive file
  Dimension dimension;
};

class SeriesReader {
 public:
  SeriesReader(const ast::Block& block, double cycleAngle, const std::string& baseDirectory,
               SourceManager& sources, Diagnostics& diagnostics)
      : block_(block),
        cycleAngle_(cycleAngle),
        baseDirectory_(baseDirectory),
        sources_(sources),
        diagnostics_(diagnostics) {}

  std::optional<ir::TimeSeries> read() {
    ir::TimeSeries series;
    series.location = block_.argument.location;
    const auto* fileName = std::get_if<ast::StringValue>(&block_.argument.kind);
    std::vector<const ast::Property*> properties;
    for (const ast::Property& p : block_.properties) properties.push_back(&p);
    PropertyReader r("`timeseries` block", properties, block_.location, diagnostics_,
                     seriesSchema());
    const std::optional<ColumnRequest> x = oneOf(r, {"time", "crank_angle"});
    const std::optional<ColumnRequest> y = oneOf(r, {"angle", "speed"});
    r.finish();
    if (!fileName) {
      diagnostics_.report(Code::WrongValueKind, block_.argument.location,
                          "`timeseries` takes a file name in double quotes");
      return std::nullopt;
    }
    if (!x || !y) return std::nullopt;
    series.file = fileName->text;
    series.abscissa =
        x->key == "time" ? ir::TimeSeries::Abscissa::Time : ir::TimeSeries::Abscissa::CrankAngle;
    series.ordinate =
        y->key == "angle" ? ir::TimeSeries::Ordinate::Angle : ir::TimeSeries::Ordinate::Speed;

    std::filesystem::path path(series.file);
    if (path.is_relative()) path = std::filesystem::path(baseDirectory_) / path;
    const SourceManager::Loaded loaded = sources_.load(path.string(), kMaxCsvBytes);
    if (loaded.tooLarge) {
      diagnostics_.report(Code::LimitExceeded, block_.argument.location,
                          "the time-series file `" + path.string() + "` has " +
                              rt::formatShort(static_cast<double>(loaded.size) / 1048576.0) +
                              " MB; a time series has at most " +
                              std::to_string(kMaxCsvBytes >> 20) + " MB (one engine cycle)");
      return std::nullopt;
    }
    if (loaded.file < 0) {
      diagnostics_.report(Code::UnreadableFile, block_.argument.location,
                          "cannot read the time-series file `" + path.string() +
                              "`: " + loaded.why);
      return std::nullopt;
    }
    const int file = loaded.file;
    const SourceFile& source = sources_.file(file);
    if (!withinLimits(source)) return std::nullopt;
    if (const Location bad = source.firstInvalidUtf8(file); bad.valid()) {
      diagnostics_.report(Code::CsvMalformed, bad,
                          "the time-series file is not UTF-8 text here (another encoding, or not text?); save it as UTF-8");
      return std::nullopt;
    }
    series.fileHash = hashHex(source.text);
    const CsvTable table = parseCsv(source, file);
    if (table.header.empty()) {
      diagnostics_.report(Code::CsvMalformed, Location{file, 1, 1, 1},
                          "the time-series file is empty; it needs a header row and data rows");
      return std::nullopt;
    }
    // Not a CSV file at all (a file named by mistake): said without quoting it.
    if (table.header.size() < 2) {
      diagnostics_.report(Code::CsvMalformed, block_.argument.location,
                          "`" + path.string() +
                              "` is not a CSV file of a time series: its first line has no "
                              "comma-separated columns");
      return std::nullopt;
    }
    const int xColumn = findColumn(table, *x, file);
    const int yColumn = findColumn(table, *y, file);
    if (xColumn < 0 || yColumn < 0) return std::nullopt;
    const std::optional<double> xScale = columnScale(table.header[xColumn], *x);
    const std::optional<double> yScale = columnScale(table.header[yColumn], *y);
    if (!xScale || !yScale) return std::nullopt;

    std::vector<double> xs, ys;
    std::vector<Location> rowLocations;
    int errors = 0;
    for (const std::vector<Cell>& row : table.rows) {
      if (row.size() != table.header.size()) {
        Location at = row.front().location;
        at.length = 1;
        if (errors++ < kMaxCsvErrors)
          diagnostics_.report(Code::CsvMalformed, at,
                              "this row has " + std::to_string(row.size()) +
                                  " cells; the header has " + std::to_string(table.header.size()));
        continue;
      }
      const std::optional<double> xv = number(row[static_cast<std::size_t>(xColumn)], errors);
      const std::optional<double> yv = number(row[static_cast<std::size_t>(yColumn)], errors);
      if (!xv || !yv) continue;
      xs.push_back(*xv * *xScale);
      ys.push_back(*yv * *yScale);
      rowLocations.push_back(row[static_cast<std::size_t>(xColumn)].location);
    }
    if (errors > kMaxCsvErrors) {
      diagnostics_.report(
          Code::CsvMalformed, Location{file, 1, 1, 1},
          std::to_string(errors - kMaxCsvErrors) + " more malformed cells not shown");
    }
    if (errors > 0) return std::nullopt;
    if (xs.size() < 4) {
      diagnostics_.report(Code::SeriesTooShort, block_.argument.location,
                          "the time series has " + std::to_string(xs.size()) +
                              " rows; it needs at least 4 covering one engine cycle");
      return std::nullopt;
    }
    for (std::size_t i = 1; i < xs.size(); ++i) {
      if (!(xs[i] > xs[i - 1])) {
        diagnostics_.report(Code::SeriesNotIncreasing, rowLocations[i],
                            "the `" + x->column + "` column must increase from row to row");
        return std::nullopt;
      }
    }
    return convert(std::move(series), xs, ys, *x, rowLocations.back());
  }

 private:
  // The one of `keys` given; its column's values have the key's dimension.
  std::optional<ColumnRequest> oneOf(PropertyReader& r, const std::vector<std::string>& keys) {
    std::optional<ColumnRequest> found;
    for (const std::string& key : keys) {
      const Dimension dimension = r.schema(key).dimension();
      const ast::Property* p = r.find(key);
      if (!p) continue;
      const std::optional<std::string> column = r.string(key);
      if (!column) return std::nullopt;
      if (found) {
        diagnostics_.report(Code::ConflictingProperties, p->keyLocation,
                            "give either `" + found->key + "` or `" + key + "`, not both");
        return std::nullopt;
      }
      found = ColumnRequest{key, *column, p->value->location, dimension};
    }
    if (!found) {
      std::string names;
      for (std::size_t i = 0; i < keys.size(); ++i) names += (i ? "` or `" : "`") + keys[i];
      diagnostics_.report(Code::MissingProperty, block_.location,
                          "the `timeseries` block needs " + names + "`, naming a column, e.g. `" +
                              r.schema(keys.front()).example + "`");
    }
    return found;
  }

  // A file of sane size: no line longer than kMaxCsvLineBytes, at most
  // kMaxCsvRows lines (said once, at the drive file, without quoting the CSV).
  bool withinLimits(const SourceFile& source) {
    const std::size_t lines = source.lineStarts.size();
    for (std::size_t i = 0; i < lines; ++i) {
      const std::size_t end = i + 1 < lines ? source.lineStarts[i + 1] : source.text.size();
      if (end - source.lineStarts[i] > kMaxCsvLineBytes) {
        diagnostics_.report(Code::LimitExceeded, block_.argument.location,
                            "line " + std::to_string(i + 1) + " of the time-series file has " +
                                rt::formatShort(static_cast<double>(end - source.lineStarts[i]) /
                                                1024.0) +
                                " KB; a line has at most " +
                                std::to_string(kMaxCsvLineBytes >> 10) + " KB");
        return false;
      }
    }
    // Lines that hold text (a final line break opens no line), with some to
    // spare for a header, comments and blank lines.
    const std::size_t texts = lines - (!source.text.empty() && source.text.back() == '\n');
    if (texts > static_cast<std::size_t>(kMaxCsvRows) + 1000) {
      diagnostics_.report(Code::LimitExceeded, block_.argument.location,
                          "the time-series file has " + rt::formatWhole(static_cast<double>(texts)) +
                              " lines; a time series has at most " +
                              rt::formatWhole(kMaxCsvRows) +
                              " rows (one engine cycle every 0.01 deg is 72 000)");
      return false;
    }
    return true;
  }

  int findColumn(const CsvTable& table, const ColumnRequest& request, int file) {
    std::string available;
    constexpr std::size_t kListed = 8;
    int found = -1;
    for (std::size_t i = 0; i < table.header.size(); ++i) {
      if (table.header[i].text == request.column) {
        if (found >= 0) {
          diagnostics_.report(Code::CsvMalformed, table.header[i].location,
                              "the time-series file has two columns \"" + request.column +
                                  "\"; which one is meant?");
          diagnostics_.note(table.header[static_cast<std::size_t>(found)].location,
                            "the first of them");
          return -1;
        }
        found = static_cast<int>(i);
      }
      if (i < kListed) available += (i ? ", \"" : "\"") + excerpt(table.header[i].text) + "\"";
    }
    if (found >= 0) return found;
    if (table.header.size() > kListed)
      available += " and " + std::to_string(table.header.size() - kListed) + " more";
    diagnostics_.report(Code::CsvColumnMissing, request.location,
                        "the time-series file has no column \"" + excerpt(request.column) + "\"");
    // Without quoting the file's line: a short excerpt of each name only.
    diagnostics_.note({}, "the columns of `" + sources_.file(file).path + "` (line " +
                              std::to_string(table.header.front().location.line) + ") are " +
                              available);
    return -1;
  }

  std::optional<double> columnScale(const Cell& header, const ColumnRequest& request) {
    const std::string unitText = unitInBrackets(header.text);
    if (unitText.empty()) {
      diagnostics_.report(Code::CsvMalformed, header.location,
                          "column \"" + header.text +
                              "\" has no unit; write it in brackets, e.g. \"" + header.text + " [" +
                              (request.dimension == dim::time() ? "s" : "deg") + "]\"");
      return std::nullopt;
    }
    const auto factors = splitUnitText(unitText);
    if (!factors) {
      diagnostics_.report(Code::UnknownUnit, header.location,
                          "`" + unitText + "` in column \"" + header.text + "\" is not a unit");
      return std::nullopt;
    }
    const UnitResult unit = evaluateUnit(*factors);
    if (!unit.scale) {
      diagnostics_.report(Code::UnknownUnit, header.location, unit.error);
      return std::nullopt;
    }
    if (!(unit.scale->dimension == request.dimension)) {
      diagnostics_.report(Code::DimensionMismatch, header.location,
                          "`" + request.key + "` expects " + describe(request.dimension) +
                              ", but column \"" + header.text + "\" holds " +
                              describeFound(unit.scale->dimension));
      return std::nullopt;
    }
    return unit.scale->factor;
  }

  std::optional<double> number(const Cell& cell, int& errors) {
    double value = 0;
    const char* begin = cell.text.data();
    const char* end = begin + cell.text.size();
    if (!cell.text.empty() && *begin == '+') ++begin;
    const auto [ptr, ec] = std::from_chars(begin, end, value);
    if (cell.text.empty() || ec != std::errc() || ptr != end || !std::isfinite(value)) {
      if (errors++ < kMaxCsvErrors)
        diagnostics_.report(Code::CsvMalformed, cell.location,
                            cell.text.empty() ? std::string("empty cell; a number is needed")
                                              : "`" + cell.text + "` is not a number");
      return std::nullopt;
    }
    return value;
  }

  // To one cycle of the deviation over the nominal crank angle in [0, cycle).
  std::optional<ir::TimeSeries> convert(ir::TimeSeries series, const std::vector<double>& xs,
                                        const std::vector<double>& ys, const ColumnRequest& x,
                                        Location lastRow) {
    const double span = xs.back() - xs.front();
    const std::size_t n = xs.size() - 1;  // the last row closes the cycle
    if (series.abscissa == ir::TimeSeries::Abscissa::CrankAngle) {
      if (std::abs(span / cycleAngle_ - 1) > 1e-6) {
        diagnostics_.report(Code::SeriesTooShort, x.location,
                            "the `" + x.column + "` column spans " + degrees(span) +
                                " deg; a time series holds exactly one engine cycle (" +
                                degrees(cycleAngle_) + " deg, the last row closing it)");
        return std::nullopt;
      }
    } else {
      series.measuredSpeed = cycleAngle_ / span;
    }
    // Nominal crank angle of each row.
    std::vector<double> theta(xs.size());
    for (std::size_t i = 0; i < xs.size(); ++i)
      theta[i] = cycleAngle_ * (xs[i] - xs.front()) / span;

    std::vector<double> deviation(xs.size());
    if (series.ordinate == ir::TimeSeries::Ordinate::Angle) {
      deviation = ys;
    } else {
      // The speed's periodic cubic spline (the one the angle's spline is
      // fitted through otherwise), integrated exactly: Simpson's rule is exact
      // on each cubic piece. The mean speed is its integral over the cycle,
      // so that the relative deviation integrates to zero over it.
      const rt::PeriodicSpline speed(std::span<const double>(theta).first(n),
                                     std::span<const double>(ys).first(n),
                                     cycleAngle_);
      std::vector<double> integral(n);  // of the speed over each interval
      double mean = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const double h = theta[i + 1] - theta[i];
        integral[i] = h / 6 *
                      (speed.evaluate(theta[i]).value + 4 * speed.evaluate(theta[i] + h / 2).value +
                       speed.evaluate(theta[i + 1]).value);
        mean += integral[i];
      }
      mean /= cycleAngle_;
      if (!(mean > 0)) {
        diagnostics_.report(Code::CsvMalformed, series.location,
                            "the mean crank speed of the series is not positive");
        return std::nullopt;
      }
      if (series.abscissa == ir::TimeSeries::Abscissa::Time &&
          std::abs(mean / series.measuredSpeed - 1) > 0.01) {
        diagnostics_.report(Code::SeriesMeanSpeed, series.location,
                            "the series' mean speed (" + rpm(mean) +
                                " rpm) differs from the speed "
                                "its duration implies for one engine cycle (" +
                                rpm(series.measuredSpeed) + " rpm)");
      }
      // d(deviation)/d(theta) = speed / mean - 1, then shifted to zero mean.
      deviation[0] = 0;
      for (std::size_t i = 0; i < n; ++i)
        deviation[i + 1] = deviation[i] + integral[i] / mean - (theta[i + 1] - theta[i]);
      double average = 0;
      for (std::size_t i = 0; i < n; ++i)
        average += 0.5 * (deviation[i] + deviation[i + 1]) * (theta[i + 1] - theta[i]);
      average /= cycleAngle_;
      for (double& d : deviation) d -= average;
    }
    // Periodicity: the closing row should repeat the first (for a speed
    // series its speed: the integrated angle closes by construction).
    const bool angle = series.ordinate == ir::TimeSeries::Ordinate::Angle;
    const std::vector<double>& closing = angle ? deviation : ys;
    const auto [lo, hi] = std::minmax_element(closing.begin(), closing.end());
    const double gap = std::abs(closing.back() - closing.front());
    if (gap > 0.01 * (*hi - *lo) + 1e-12 * std::max(1.0, std::abs(*hi))) {
      lastRow.length = 1;
      diagnostics_.report(
          Code::SeriesNotClosed, lastRow,
          "the last row of the time series differs from the first by " +
              (angle ? degrees(gap) + " deg of crank angle"
                                    : rt::formatShort(gap * 30 / std::numbers::pi, 6) + " rpm") +
              "; the cycle is treated as periodic and the last row as the first of the next "
              "cycle");
    }
    series.crankAngle.assign(theta.begin(), theta.end() - 1);
    series.deviation.assign(deviation.begin(), deviation.end() - 1);
    return series;
  }

  // Six significant digits: a span of 719.99 deg is not "720 deg".
  static std::string degrees(double rad) {
    return rt::formatShort(rad * 180 / std::numbers::pi, 6);
  }
  static std::string rpm(double w) { return rt::formatRpm(w); }

  const ast::Block& block_;
  double cycleAngle_;
  const std::string& baseDirectory_;
  SourceManager& sources_;
  Diagnostics& diagnostics_;
};

}  // namespace

const ElementSchema& seriesSchema() {
  static const ElementSchema s{
      "`timeseries` block",
      {
          {.key = "time",
           .shape = ValueShape::Column,
           .unit = "s",
           .fallback = "one of the two",
           .example = "time = \"time [s]\"",
           .meaning = "the column of the time; the series then belongs to one engine speed, "
                      "the one it was measured at"},
          {.key = "crank_angle",
           .shape = ValueShape::Column,
           .unit = "deg",
           .fallback = "one of the two",
           .meaning = "the column of the crank angle; the series then scales to any speed"},
          {.key = "angle",
           .shape = ValueShape::Column,
           .unit = "deg",
           .fallback = "one of the two",
           .example = "angle = \"angle deviation [deg]\"",
           .meaning = "the column of the crank's angle deviation from uniform rotation"},
          {.key = "speed",
           .shape = ValueShape::Column,
           .unit = "rpm",
           .fallback = "one of the two",
           .meaning = "the column of the crank's speed"},
      }};
  return s;
}

std::optional<ir::TimeSeries> readTimeSeries(const ast::Block& block, double cycleAngle,
                                             const std::string& baseDirectory,
                                             SourceManager& sources, Diagnostics& diagnostics) {
  SeriesReader reader(block, cycleAngle, baseDirectory, sources, diagnostics);
  return reader.read();
}

}  // namespace beltc
