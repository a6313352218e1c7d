#include "rv/raw/raw_series.hpp"

#include <algorithm>
#include <cctype>
#include <system_error>

#include "rv/core/error.hpp"

namespace rv::raw {

namespace fs = std::filesystem;

fs::path raw_series_folder(const fs::path& dir) {
  std::error_code ec;
  return fs::is_directory(dir / "raw", ec) ? dir / "raw" : dir;
}

std::vector<fs::path> list_raw_series(const fs::path& dir) {
  const fs::path folder = raw_series_folder(dir);
  std::vector<fs::path> files;
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    std::error_code type_ec;
    if (name.empty() || name.front() == '.' || name == "manifest.json" ||
        !it->is_regular_file(type_ec))
      continue;
    files.push_back(it->path());
  }
  if (ec)
    throw Error({.file = folder.string(),
                 .expected = "a readable folder of raw frames",
                 .got = ec.message()},
                "cannot list the series");
  // Names equal as numbers ("a7", "a007") fall back to byte order: the order never depends
  // on the order the file system lists them in.
  std::sort(files.begin(), files.end(), [](const fs::path& a, const fs::path& b) {
    const std::string x = a.filename().string(), y = b.filename().string();
    return natural_less(x, y) || (!natural_less(y, x) && x < y);
  });
  return files;
}

bool natural_less(std::string_view a, std::string_view b) noexcept {
  const auto digit = [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; };
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (digit(a[i]) && digit(b[j])) {
      std::size_t ie = i, je = j;
      while (ie < a.size() && digit(a[ie]))
        ++ie;
      while (je < b.size() && digit(b[je]))
        ++je;
      std::string_view na = a.substr(i, ie - i), nb = b.substr(j, je - j);
      na.remove_prefix(std::min(na.find_first_not_of('0'), na.size()));
      nb.remove_prefix(std::min(nb.find_first_not_of('0'), nb.size()));
      if (na.size() != nb.size())
        return na.size() < nb.size();
      if (na != nb)
        return na < nb;
      i = ie;
      j = je;
    } else {
      if (a[i] != b[j])
        return static_cast<unsigned char>(a[i]) < static_cast<unsigned char>(b[j]);
      ++i;
      ++j;
    }
  }
  return a.size() - i < b.size() - j;
}

}  // namespace rv::raw
