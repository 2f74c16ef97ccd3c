#include "batch_manifest.h"

#include <cctype>
#include <charconv>
#include <fstream>
#include <set>
#include <sstream>

#include "cli.h"
#include "voxflow/data/image_size_limit.h"
#include "voxflow/io/json_parse.h"

namespace voxflow::cli {
namespace {

// A manifest is a list of jobs, not data: a bound keeps a wrong file (a
// volume passed by mistake) from being read whole into memory.
constexpr std::uintmax_t kMaxManifestBytes = 64u << 20;
constexpr std::size_t kMaxNameLength = 128;

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& where, const std::string& what) {
  throw UsageError("manifest " + file.string() + ": " + where + ": " + what);
}

// A name becomes a folder under --out, so it must not climb out of it nor
// collide with the summary.
std::optional<std::string> nameProblem(const std::string& name) {
  if (name.empty()) return "the name is empty";
  if (name.size() > kMaxNameLength) return "the name is longer than " + std::to_string(kMaxNameLength) + " characters";
  if (name.front() == '.') return "the name '" + name + "' starts with '.'";
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-'))
      return "the name '" + name + "' has a character other than letters, digits, '.', '_' and '-'";
  if (name == "summary.json") return "the name 'summary.json' is the summary's";
  return std::nullopt;
}

std::optional<glm::ivec2> parseSizeText(const std::string& text) {
  const auto x = text.find('x');
  if (x == std::string::npos) return std::nullopt;
  glm::ivec2 size(0);
  auto a = std::from_chars(text.data(), text.data() + x, size.x);
  auto b = std::from_chars(text.data() + x + 1, text.data() + text.size(), size.y);
  if (a.ec != std::errc() || b.ec != std::errc() || a.ptr != text.data() + x || b.ptr != text.data() + text.size())
    return std::nullopt;
  return size;
}

void checkSize(const glm::ivec2& size, const std::filesystem::path& file, const std::string& where) {
  if (size.x < 1 || size.y < 1 || size.x > kMaxImageSide || size.y > kMaxImageSide)
    fail(file, where, "each side must be between 1 and " + std::to_string(kMaxImageSide) + " pixels");
}

std::filesystem::path anchored(const std::filesystem::path& file, const std::string& workspace) {
  const std::filesystem::path p(workspace);
  return p.is_absolute() ? p : file.parent_path() / p;
}

// Every job named once, so no two write the same folder.
void checkNames(const BatchManifest& m, const std::vector<std::string>& where) {
  std::set<std::string> seen;
  for (std::size_t i = 0; i < m.jobs.size(); ++i) {
    if (auto problem = nameProblem(m.jobs[i].name)) fail(m.file, where[i], *problem);
    if (!seen.insert(m.jobs[i].name).second) fail(m.file, where[i], "a second job named '" + m.jobs[i].name + "'");
  }
  if (m.jobs.empty()) fail(m.file, "jobs", "there are no jobs");
}

// RFC 4180 fields: quoted fields may hold commas, doubled quotes and line
// breaks; rows end at LF or CRLF. Each row keeps the line it started on.
struct CsvRow {
  std::size_t line = 0;
  std::vector<std::string> fields;
};

std::vector<CsvRow> splitCsv(const std::string& text, const std::filesystem::path& file) {
  std::vector<CsvRow> rows;
  CsvRow row;
  std::string field;
  std::size_t line = 1;
  row.line = 1;
  bool quoted = false, wasQuoted = false, any = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < text.size() && text[i + 1] == '"') {
          field += '"';
          ++i;
        } else {
          quoted = false;
        }
      } else {
        if (c == '\n') ++line;
        field += c;
      }
      continue;
    }
    if (c == '"') {
      if (!field.empty() || wasQuoted) fail(file, "line " + std::to_string(line), "a quote inside an unquoted field");
      quoted = wasQuoted = any = true;
    } else if (c == ',') {
      row.fields.push_back(std::move(field));
      field.clear();
      wasQuoted = false;
      any = true;
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      if (any || !field.empty()) {
        row.fields.push_back(std::move(field));
        rows.push_back(std::move(row));
      }
      field.clear();
      row = CsvRow{};
      row.line = ++line;
      wasQuoted = any = false;
    } else {
      if (wasQuoted) fail(file, "line " + std::to_string(line), "text after a closing quote");
      field += c;
      any = true;
    }
  }
  if (quoted) fail(file, "line " + std::to_string(row.line), "a quoted field is not closed");
  if (any || !field.empty()) {
    row.fields.push_back(std::move(field));
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace

BatchManifest parseJsonManifest(const std::string& text, const std::filesystem::path& file) {
  nlohmann::json doc;
  try {
    doc = parseJson(text);
  } catch (const nlohmann::json::parse_error& e) {
    fail(file, "byte " + std::to_string(e.byte), "not JSON (" + std::string(e.what()) + ")");
  }
  if (!doc.is_object()) fail(file, "top level", "expects an object with \"format\": \"voxflow-batch\"");
  if (doc.value("format", nlohmann::json()) != "voxflow-batch")
    fail(file, "format", "expects \"voxflow-batch\"");
  if (doc.value("version", nlohmann::json()) != 1) fail(file, "version", "expects 1 (the only version there is)");
  if (!doc.contains("jobs") || !doc["jobs"].is_array()) fail(file, "jobs", "expects an array of jobs");
  BatchManifest m;
  m.file = file;
  std::vector<std::string> where;
  const auto& jobs = doc["jobs"];
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const std::string at = "jobs[" + std::to_string(i) + "]";
    const auto& j = jobs[i];
    if (!j.is_object()) fail(file, at, "expects an object with \"name\" and \"workspace\"");
    for (auto it = j.begin(); it != j.end(); ++it)
      if (it.key() != "name" && it.key() != "workspace" && it.key() != "set" && it.key() != "size")
        fail(file, at + "." + it.key(), "unknown field (a job has name, workspace, set, size)");
    BatchJob job;
    if (!j.contains("name") || !j["name"].is_string()) fail(file, at + ".name", "expects a string");
    job.name = j["name"].get<std::string>();
    if (!j.contains("workspace") || !j["workspace"].is_string() || j["workspace"].get<std::string>().empty())
      fail(file, at + ".workspace", "expects the path of a workspace file");
    job.workspace = anchored(file, j["workspace"].get<std::string>());
    if (j.contains("set")) {
      if (!j["set"].is_object()) fail(file, at + ".set", "expects an object {\"proc.prop\": value}");
      for (auto it = j["set"].begin(); it != j["set"].end(); ++it) {
        // Strings go as they are (--set raycaster.mode=mip); anything else as its JSON.
        const std::string value = it->is_string() ? it->get<std::string>() : it->dump();
        job.sets.push_back(it.key() + "=" + value);
      }
    }
    if (j.contains("size")) {
      const auto& s = j["size"];
      if (!s.is_array() || s.size() != 2 || !s[0].is_number_integer() || !s[1].is_number_integer())
        fail(file, at + ".size", "expects [width, height] in pixels");
      // Compare as 64-bit first: a huge number must not wrap into a valid int.
      const auto w = s[0].get<long long>(), h = s[1].get<long long>();
      if (w < 1 || h < 1 || w > kMaxImageSide || h > kMaxImageSide)
        fail(file, at + ".size", "each side must be between 1 and " + std::to_string(kMaxImageSide) + " pixels");
      job.size = glm::ivec2(static_cast<int>(w), static_cast<int>(h));
    }
    m.jobs.push_back(std::move(job));
    where.push_back(at + ".name");
  }
  checkNames(m, where);
  return m;
}

BatchManifest parseCsvManifest(const std::string& text, const std::filesystem::path& file) {
  auto rows = splitCsv(text, file);
  if (rows.empty()) fail(file, "line 1", "expects a header row: name,workspace[,size][,PROC.PROP]...");
  const auto& header = rows.front().fields;
  int nameCol = -1, workspaceCol = -1, sizeCol = -1;
  for (std::size_t c = 0; c < header.size(); ++c) {
    const std::string& h = header[c];
    const std::string at = "line 1, column " + std::to_string(c + 1);
    if (h == "name") nameCol = static_cast<int>(c);
    else if (h == "workspace") workspaceCol = static_cast<int>(c);
    else if (h == "size") sizeCol = static_cast<int>(c);
    else if (h.find('.') == std::string::npos || h.front() == '.' || h.back() == '.')
      fail(file, at, "'" + h + "' is neither name, workspace, size nor PROC.PROP");
    for (std::size_t d = 0; d < c; ++d)
      if (header[d] == h) fail(file, at, "a second column '" + h + "'");
  }
  if (nameCol < 0 || workspaceCol < 0) fail(file, "line 1", "the header needs the columns name and workspace");
  BatchManifest m;
  m.file = file;
  std::vector<std::string> where;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    const auto& row = rows[r];
    const std::string at = "line " + std::to_string(row.line);
    if (row.fields.size() != header.size())
      fail(file, at, std::to_string(row.fields.size()) + " fields, the header has " + std::to_string(header.size()));
    BatchJob job;
    job.name = row.fields[nameCol];
    if (row.fields[workspaceCol].empty()) fail(file, at + " (workspace)", "no workspace");
    job.workspace = anchored(file, row.fields[workspaceCol]);
    for (std::size_t c = 0; c < header.size(); ++c) {
      const std::string& value = row.fields[c];
      if (static_cast<int>(c) == nameCol || static_cast<int>(c) == workspaceCol) continue;
      if (static_cast<int>(c) == sizeCol) {
        if (value.empty()) continue;
        auto size = parseSizeText(value);
        if (!size) fail(file, at + " (size)", "expects WIDTHxHEIGHT, got '" + value + "'");
        checkSize(*size, file, at + " (size)");
        job.size = size;
      } else if (!value.empty()) {
        job.sets.push_back(header[c] + "=" + value);
      }
    }
    m.jobs.push_back(std::move(job));
    where.push_back(at);
  }
  checkNames(m, where);
  return m;
}

BatchManifest readBatchManifest(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw UsageError("manifest " + file.string() + ": not a file");
  if (std::filesystem::file_size(file, ec) > kMaxManifestBytes)
    throw UsageError("manifest " + file.string() + ": larger than " + std::to_string(kMaxManifestBytes >> 20) +
                     " MB; a manifest lists jobs");
  std::ifstream in(file, std::ios::binary);
  if (!in.is_open()) throw UsageError("manifest " + file.string() + ": cannot be opened");
  std::ostringstream text;
  text << in.rdbuf();
  const bool csv = file.extension() == ".csv" || file.extension() == ".CSV";
  return csv ? parseCsvManifest(text.str(), file) : parseJsonManifest(text.str(), file);
}

}  // namespace voxflow::cli
