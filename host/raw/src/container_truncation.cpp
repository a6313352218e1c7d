#include "container_truncation.hpp"

#include <array>
#include <cstring>
#include <set>
#include <vector>

namespace rv::raw::detail {
namespace {

class Reader {
 public:
  Reader(std::span<const std::uint8_t> bytes, bool little) : bytes_(bytes), little_(little) {}
  std::uint64_t size() const { return bytes_.size(); }
  bool has(std::uint64_t offset, std::uint64_t length) const {
    return offset <= bytes_.size() && length <= bytes_.size() - offset;
  }
  std::uint32_t u16(std::uint64_t at) const { return value(at, 2); }
  std::uint32_t u32(std::uint64_t at) const { return value(at, 4); }

 private:
  std::uint32_t value(std::uint64_t at, int length) const {
    std::uint32_t v = 0;
    for (int i = 0; i < length; ++i) {
      const std::uint32_t b = bytes_[at + static_cast<std::uint64_t>(little_ ? length - 1 - i : i)];
      v = (v << 8) | b;
    }
    return v;
  }
  std::span<const std::uint8_t> bytes_;
  bool little_;
};

std::string cut(const Reader& r, const std::string& what, std::uint64_t begin, std::uint64_t end) {
  return "truncated: the file is " + std::to_string(r.size()) + " bytes but " + what +
         " lies at bytes " + std::to_string(begin) + "–" + std::to_string(end) +
         " (cut short when copied, or the card was pulled?)";
}

// TIFF 6.0 field types → bytes per value (0: unknown type, skipped).
std::uint64_t type_size(std::uint32_t type) {
  constexpr std::array<std::uint64_t, 14> sizes{0, 1, 1, 2, 4, 8, 1, 1, 2, 4, 8, 4, 8, 4};
  return type < sizes.size() ? sizes[type] : 0;
}

struct Entry {
  std::uint32_t tag, type, count;
  std::uint64_t data_at;  // where the values are (inline or out of line)
};

std::vector<std::uint64_t> values(const Reader& r, const Entry& e) {
  std::vector<std::uint64_t> out;
  const std::uint64_t size = type_size(e.type);
  if (size != 2 && size != 4)
    return out;
  for (std::uint64_t i = 0; i < e.count && i < 1u << 20; ++i)
    out.push_back(size == 2 ? r.u16(e.data_at + 2 * i) : r.u32(e.data_at + 4 * i));
  return out;
}

std::optional<std::string> walk_tiff(const Reader& r) {
  std::vector<std::uint64_t> pending{r.u32(4)};
  std::set<std::uint64_t> seen;
  while (!pending.empty() && seen.size() < 256) {
    const std::uint64_t at = pending.back();
    pending.pop_back();
    if (at == 0 || !seen.insert(at).second)
      continue;
    if (!r.has(at, 2))
      return cut(r, "a TIFF directory", at, at + 2);
    const std::uint64_t count = r.u16(at);
    if (!r.has(at + 2, 12 * count + 4))
      return cut(r, "the TIFF directory at byte " + std::to_string(at), at, at + 6 + 12 * count);
    std::vector<Entry> entries;
    for (std::uint64_t i = 0; i < count; ++i) {
      const std::uint64_t e = at + 2 + 12 * i;
      Entry entry{r.u16(e), r.u16(e + 2), r.u32(e + 4), e + 8};
      const std::uint64_t bytes = type_size(entry.type) * entry.count;
      if (bytes > 4) {
        entry.data_at = r.u32(e + 8);
        if (!r.has(entry.data_at, bytes))
          return cut(r, "the data of TIFF tag " + std::to_string(entry.tag), entry.data_at,
                     entry.data_at + bytes);
      }
      entries.push_back(entry);
    }
    const auto find = [&](std::uint32_t tag) -> const Entry* {
      for (const Entry& e : entries)
        if (e.tag == tag)
          return &e;
      return nullptr;
    };
    // Strips (273/279) and tiles (324/325): offsets and byte counts pair up.
    struct Pieces {
      std::uint32_t offsets_tag, counts_tag;
      const char* name;
    };
    for (const auto& [offsets_tag, counts_tag, name] :
         std::array<Pieces, 2>{{{273u, 279u, "image strip"}, {324u, 325u, "image tile"}}}) {
      const Entry* offsets = find(offsets_tag);
      const Entry* counts = find(counts_tag);
      if (offsets == nullptr || counts == nullptr)
        continue;
      const auto o = values(r, *offsets);
      const auto c = values(r, *counts);
      for (std::size_t k = 0; k < o.size() && k < c.size(); ++k)
        if (!r.has(o[k], c[k]))
          return cut(r, std::string(name) + " " + std::to_string(k), o[k], o[k] + c[k]);
    }
    for (const std::uint32_t child : {330u, 34665u})  // SubIFDs, Exif IFD
      if (const Entry* e = find(child))
        for (const std::uint64_t offset : values(r, *e))
          pending.push_back(offset);
    pending.push_back(r.u32(at + 2 + 12 * count));  // the next IFD in the chain
  }
  return std::nullopt;
}

std::optional<std::string> walk_ciff(const Reader& r) {
  const std::uint64_t heap = r.u32(2);
  if (!r.has(heap, 4))
    return cut(r, "the CRW (CIFF) heap", heap, heap + 4);
  const std::uint64_t end = r.size();
  const std::uint64_t directory = heap + r.u32(end - 4);
  if (directory + 2 > end - 4)
    return "truncated: the Canon CRW (CIFF) directory that the file's last four bytes point to "
           "(byte " +
           std::to_string(directory) + ") lies outside the " + std::to_string(end) +
           "-byte file: its end, which holds the directory, is missing (cut short when copied?)";
  const std::uint64_t entries = r.u16(directory);
  if (directory + 2 + 10 * entries > end - 4)
    return cut(r, "the CRW (CIFF) directory's " + std::to_string(entries) + " entries", directory,
               directory + 2 + 10 * entries);
  return std::nullopt;
}

}  // namespace

std::optional<std::string> truncation_diagnosis(std::span<const std::uint8_t> bytes) {
  if (bytes.size() < 8)
    return std::nullopt;
  const bool ii = bytes[0] == 'I' && bytes[1] == 'I';
  const bool mm = bytes[0] == 'M' && bytes[1] == 'M';
  if (!ii && !mm)
    return std::nullopt;
  const Reader r(bytes, ii);
  if (bytes.size() >= 14 && std::memcmp(bytes.data() + 6, "HEAPCCDR", 8) == 0)
    return walk_ciff(r);
  if (r.u16(2) == 42)
    return walk_tiff(r);
  return std::nullopt;
}

}  // namespace rv::raw::detail
