// Copyright (c) 2026 The Surface_partitioning authors.
// This file is part of Surface_partitioning, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A bounds-checked cursor over a whole file held in memory, shared by the FE readers
// (Gmsh, VTK, Abaqus). Every read names the file in its error, never runs past the end,
// and never allocates from a count before the bytes behind it have been seen.

#ifndef CGAL_SURFACE_PARTITIONING_IO_INTERNAL_FILE_SCANNER_H
#define CGAL_SURFACE_PARTITIONING_IO_INTERNAL_FILE_SCANNER_H

#include <CGAL/Surface_partitioning/errors.h>

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace CGAL {
namespace Surface_partitioning {
namespace IO {
namespace internal {

// The whole file in memory, read in one call when its size is known (a pipe or a special
// file is read in chunks). On a 71 MB OFF: 0.59 s through istreambuf_iterator, whose string
// doubles and copies as it grows, 0.28 s in one read (most of it the kernel zeroing fresh pages).
inline std::string read_whole_file(const std::string& path)
{
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if(!file) throw Invalid_input(path + ": cannot be opened");
  std::string text;
  struct stat st;
  if(::fstat(::fileno(file.get()), &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0)
  {
    text.resize(std::size_t(st.st_size));
    text.resize(std::fread(&text[0], 1, text.size(), file.get()));
  }
  char chunk[1 << 16];
  for(std::size_t n; (n = std::fread(chunk, 1, sizeof chunk, file.get())) > 0;) text.append(chunk, n);
  if(std::ferror(file.get())) throw Invalid_input(path + ": cannot be read");
  return text;
}

// A file that another one includes (Nastran INCLUDE, LS-DYNA *INCLUDE) must be a regular file,
// so that an include of a device or a pipe (/dev/zero) cannot read forever.
inline void check_included_file(const std::string& path, const std::string& included_from)
{
  struct stat st;
  if(::stat(path.c_str(), &st) != 0) throw Invalid_input(included_from + ": the included file " + path + " cannot be opened");
  if(!S_ISREG(st.st_mode)) throw Invalid_input(included_from + ": the included file " + path + " is not a regular file");
}

// The bytes of a file: mapped read-only when possible (no copy, no fresh pages: 0.04 s for the
// 71 MB OFF above), else read as above.
class File_bytes
{
public:
  explicit File_bytes(const std::string& path)
  {
    const int fd = ::open(path.c_str(), O_RDONLY);
    if(fd < 0) throw Invalid_input(path + ": cannot be opened");
    struct stat st;
    if(::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0)
    {
      void* p = ::mmap(nullptr, std::size_t(st.st_size), PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
      if(p != MAP_FAILED) { m_map = static_cast<const char*>(p); m_size = std::size_t(st.st_size); }
    }
    ::close(fd);
    if(!m_map) m_text = read_whole_file(path);
  }
  ~File_bytes() { if(m_map) ::munmap(const_cast<char*>(m_map), m_size); }
  File_bytes(const File_bytes&) = delete;
  File_bytes& operator=(const File_bytes&) = delete;

  const char* data() const { return m_map ? m_map : m_text.data(); }
  std::size_t size() const { return m_map ? m_size : m_text.size(); }

private:
  const char* m_map = nullptr;
  std::size_t m_size = 0;
  std::string m_text;
};

class File_scanner
{
public:
  File_scanner(const std::string& path, const std::string& text) : m_path(path), m_begin(text.data()), m_p(text.data()), m_end(text.data() + text.size()) {}
  File_scanner(const std::string& path, const char* begin, const char* end) : m_path(path), m_begin(begin), m_p(begin), m_end(end) {}

  [[noreturn]] void fail(const std::string& what) const { throw Invalid_input(m_path + ": " + what); }

  bool at_end() const { return m_p >= m_end; }
  std::size_t remaining() const { return std::size_t(m_end - m_p); }
  std::size_t position() const { return std::size_t(m_p - m_begin); }
  const char* cursor() const { return m_p; }
  void seek(std::size_t offset)
  {
    if(offset > std::size_t(m_end - m_begin)) fail("an offset points past the end of the file");
    m_p = m_begin + offset;
  }

  void skip_spaces() { while(m_p < m_end && is_space(*m_p)) ++m_p; }
  void skip_blanks_in_line() { while(m_p < m_end && (*m_p == ' ' || *m_p == '\t' || *m_p == '\r')) ++m_p; }
  void skip_line() { while(m_p < m_end && *m_p != '\n') ++m_p; if(m_p < m_end) ++m_p; }

  /// the rest of the current line (without '\r\n'), and moves past it
  std::string line()
  {
    const char* b = m_p;
    while(m_p < m_end && *m_p != '\n') ++m_p;
    const char* e = m_p;
    if(m_p < m_end) ++m_p;
    while(e > b && (e[-1] == '\r' || e[-1] == ' ' || e[-1] == '\t')) --e;
    return std::string(b, e);
  }

  /// the next whitespace-separated token ("" at the end of the file)
  std::string token()
  {
    skip_spaces();
    const char* b = m_p;
    while(m_p < m_end && !is_space(*m_p)) ++m_p;
    return std::string(b, m_p);
  }

  /// moves past the next occurrence of `s`; false (cursor at the end) if there is none
  bool skip_past(const std::string& s)
  {
    const char* f = std::search(m_p, m_end, s.begin(), s.end());
    if(f == m_end) { m_p = m_end; return false; }
    m_p = f + s.size();
    return true;
  }

  long long integer(const char* what)
  {
    skip_spaces();
    if(m_p >= m_end) fail(std::string("truncated: expected ") + what);
    long long v = 0;
    const char* b = (*m_p == '+') ? m_p + 1 : m_p;
    const auto r = std::from_chars(b, m_end, v);
    if(r.ec == std::errc::result_out_of_range) fail(std::string(what) + " is out of range");
    if(r.ec != std::errc() || (r.ptr < m_end && !is_space(*r.ptr) && *r.ptr != ',')) fail(std::string("malformed ") + what);
    m_p = r.ptr;
    return v;
  }

  std::size_t count(const char* what, std::size_t maximum = std::size_t(1) << 40)
  {
    const long long v = integer(what);
    if(v < 0) fail(std::string(what) + " is negative");
    if(std::size_t(v) > maximum) fail(std::string(what) + " is too large (" + std::to_string(v) + ")");
    return std::size_t(v);
  }

  double real(const char* what)
  {
    skip_spaces();
    if(m_p >= m_end) fail(std::string("truncated: expected ") + what);
    double v = 0.;
    const char* b = (*m_p == '+') ? m_p + 1 : m_p;
    const auto r = std::from_chars(b, m_end, v);
    if(r.ec == std::errc::invalid_argument)
    {
      // "nan", "inf" and Fortran exponents ("1.0D+01") that from_chars does not take
      std::string t(b, std::find_if(b, m_end, [](char c) { return is_space(c) || c == ','; }));
      std::replace(t.begin(), t.end(), 'D', 'E');
      std::replace(t.begin(), t.end(), 'd', 'e');
      char* e = nullptr;
      v = std::strtod(t.c_str(), &e);
      if(e == t.c_str() || *e != '\0') fail(std::string("malformed ") + what);
      m_p = b + t.size();
      return v;
    }
    if(r.ec == std::errc::result_out_of_range) fail(std::string(what) + " is out of range");
    if(r.ptr < m_end && !is_space(*r.ptr) && *r.ptr != ',') fail(std::string("malformed ") + what);
    m_p = r.ptr;
    return v;
  }

  /// `n` raw bytes; fails if the file holds fewer
  const char* bytes(std::size_t n, const char* what)
  {
    if(n > remaining()) fail(std::string("truncated: ") + what + " needs more bytes than the file holds");
    const char* b = m_p;
    m_p += n;
    return b;
  }

  template <typename T>
  T binary(bool swap_bytes, const char* what)
  {
    T v;
    std::memcpy(&v, bytes(sizeof(T), what), sizeof(T));
    if(swap_bytes) v = byte_swapped(v);
    return v;
  }

  template <typename T>
  static T byte_swapped(T v)
  {
    unsigned char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    std::reverse(b, b + sizeof(T));
    std::memcpy(&v, b, sizeof(T));
    return v;
  }

  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

private:
  std::string m_path;
  const char* m_begin;
  const char* m_p;
  const char* m_end;
};

inline bool host_is_little_endian()
{
  const std::uint16_t one = 1;
  unsigned char b;
  std::memcpy(&b, &one, 1);
  return b == 1;
}

inline std::string lower_case(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

inline std::string upper_case(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::toupper(c)); });
  return s;
}

} // namespace internal
} // namespace IO
} // namespace Surface_partitioning
} // namespace CGAL

#endif // CGAL_SURFACE_PARTITIONING_IO_INTERNAL_FILE_SCANNER_H
