#include "load/instances_csv.hpp"

#include <cmath>
#include <sstream>
#include <string_view>

#include "load/input_file.hpp"
#include "load/value_reader.hpp"

namespace quatray {

namespace {

constexpr int kMaxErrors = 20;
const char* const kColumns[] = {"x", "y", "z", "qw", "qx", "qy", "qz", "s"};

std::string_view trimmed(std::string_view s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string_view::npos) return {};
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

/// Splits at commas, keeping each field's 1-based column. Views into the line, into a
/// vector kept from row to row: a row costs no allocation (100 000 rows: 0.05 s less).
struct Field {
  std::string_view text;
  int column;
};
void split_fields(std::string_view line, std::vector<Field>& fields) {
  fields.clear();
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    const std::size_t end = comma == std::string_view::npos ? line.size() : comma;
    fields.push_back({trimmed(line.substr(start, end - start)), static_cast<int>(start) + 1});
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
}

class CsvReader {
 public:
  CsvReader(std::string path, SourceLoc scene_loc, Diagnostics& diag)
      : path_(std::move(path)), scene_loc_(scene_loc), diag_(diag) {}

  std::optional<InstanceSet> read() {
    std::istringstream in;
    try {
      in.str(read_input_file(path_));
    } catch (const InputFileError& e) {
      diag_.error_in(scene_loc_, path_, {1, 1},
                     std::string("cannot read the instances file: ") + e.what());
      return std::nullopt;
    }
    std::string line;
    int number = 0;
    bool header_seen = false;
    while (std::getline(in, line) && errors_ < kMaxErrors) {
      ++number;
      if (trimmed(line).empty()) continue;
      if (!header_seen) {
        header_seen = true;
        if (!read_header(line, number)) return std::nullopt;
        continue;
      }
      read_row(line, number);
    }
    if (!header_seen)
      error({1, 1}, "the instances file is empty (it needs the header x,y,z,qw,qx,qy,qz)");
    if (errors_ >= kMaxErrors) error({number, 1}, "too many errors; stopped reading");
    if (errors_ > 0) return std::nullopt;
    return std::move(set_);
  }

 private:
  void error(SourceLoc loc, const std::string& message) {
    diag_.error_in(scene_loc_, path_, loc, message);
    ++errors_;
  }

  bool read_header(const std::string& line, int number) {
    split_fields(line, fields_);
    columns_ = static_cast<int>(fields_.size());
    bool ok = columns_ == 7 || columns_ == 8;
    for (int i = 0; ok && i < columns_; ++i) ok = fields_[i].text == kColumns[i];
    if (!ok)
      error({number, 1}, "the header must be x,y,z,qw,qx,qy,qz or x,y,z,qw,qx,qy,qz,s, got \"" +
                             std::string(trimmed(line)) + "\"");
    return ok;
  }

  void read_row(const std::string& line, int number) {
    split_fields(line, fields_);
    const std::vector<Field>& fields = fields_;
    if (static_cast<int>(fields.size()) != columns_) {
      error({number, 1}, "a row needs " + std::to_string(columns_) + " values, this one has " +
                             std::to_string(fields.size()));
      return;
    }
    double v[8];
    for (int i = 0; i < columns_; ++i) {
      if (!parse_number(fields[i].text, v[i]) || !std::isfinite(v[i])) {
        error({number, fields[i].column}, std::string("\"") + kColumns[i] +
                                              "\" must be a finite number, got \"" +
                                              std::string(fields[i].text) + "\"");
        return;
      }
    }
    const Quat q = quat_wxyz(v[3], v[4], v[5], v[6]);
    if (is_zero(q)) {
      error({number, fields[3].column}, "the quaternion (qw, qx, qy, qz) is zero");
      return;
    }
    if (columns_ == 8 && v[7] == 0) {
      error({number, fields[7].column}, "the scale \"s\" must not be zero");
      return;
    }
    set_.csv_positions.emplace_back(v[0], v[1], v[2]);
    set_.csv_rotations.push_back(unit_quaternion(q));
    if (columns_ == 8) set_.csv_scales.push_back(v[7]);
  }

  std::string path_;
  SourceLoc scene_loc_;
  Diagnostics& diag_;
  InstanceSet set_;
  std::vector<Field> fields_;  ///< the current line's
  int columns_ = 0;
  int errors_ = 0;
};

}  // namespace

std::optional<InstanceSet> read_instances_csv(const std::string& path, SourceLoc scene_loc,
                                              Diagnostics& diag) {
  return CsvReader(path, scene_loc, diag).read();
}

}  // namespace quatray
