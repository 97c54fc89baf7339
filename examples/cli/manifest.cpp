// The trial manifests of `gaitkin batch` and `gaitkin norms build` (docs/batch.md, "Which
// trials").
#include <algorithm>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "commands.hpp"
#include "gaitkin/io/detail/file.hpp"
#include "gaitkin/io/detail/text.hpp"

namespace gaitkin::cli {

namespace fs = std::filesystem;

// `p` against `base` when relative, made absolute and lexically normal: a trial's key in the
// database is the same whatever the folder the batch runs from.
std::string resolve_path(const std::string& p, const std::filesystem::path& base) {
  if (p.empty()) return p;
  const fs::path path(p);
  return fs::absolute(path.is_absolute() ? path : base / path).lexically_normal().string();
}

std::vector<ManifestRow> read_manifest(const std::string& path) {
  const std::string text = io::detail::read_file_text(path);
  const std::vector<io::detail::Line> lines = io::detail::split_lines(text);
  std::vector<ManifestRow> rows;
  std::vector<std::string> header;
  const fs::path base = fs::path(path).parent_path();
  for (const io::detail::Line& line : lines) {
    if (io::detail::is_blank(line.text, ',') || line.text[0] == '#') continue;
    std::vector<std::string> cells = io::detail::split_cells(line, ',', true, path);
    for (std::string& c : cells) c = std::string(io::detail::trim(c));
    if (header.empty()) {
      header = cells;
      if (std::find(header.begin(), header.end(), "trial") == header.end())
        throw FormatError(path, line.number,
                          "expected a header with a 'trial' column (trial,subject,static,visit,"
                          "condition, then any columns of your own)",
                          "line");
      std::set<std::string> seen;
      for (const std::string& h : header)
        if (h.empty() || !seen.insert(h).second)
          throw FormatError(path, line.number, "empty or repeated column name '" + h + "'", "line");
      continue;
    }
    if (cells.size() > header.size())
      throw FormatError(path, line.number,
                        "expected at most " + std::to_string(header.size()) + " cells, got " +
                            std::to_string(cells.size()),
                        "line");
    cells.resize(header.size());
    ManifestRow r;
    r.source = path + " line " + std::to_string(line.number);
    for (std::size_t c = 0; c < header.size(); ++c) {
      const std::string& h = header[c];
      if (h == "trial")
        r.trial = resolve_path(cells[c], base);
      else if (h == "subject")
        r.subject = resolve_path(cells[c], base);
      else if (h == "static")
        r.static_path = resolve_path(cells[c], base);
      else if (h == "visit")
        r.visit = cells[c];
      else if (h == "condition")
        r.condition = cells[c];
      else
        r.attributes.emplace_back(h, cells[c]);
    }
    if (r.trial.empty()) throw FormatError(path, line.number, "the 'trial' cell is empty", "line");
    rows.push_back(std::move(r));
  }
  return rows;
}

}  // namespace gaitkin::cli
