// Copyright (c) 2026 The Surface_partitioning authors.
// This file is part of Surface_partitioning, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// VTK files: reading legacy `.vtk` (UNSTRUCTURED_GRID or POLYDATA, ASCII or binary, file
// versions up to 4.2 and 5.1) and XML `.vtu` (ASCII, base64 or appended data, raw or
// zlib-compressed), writing `.vtu` with patch ids and curvatures for ParaView.
//
// Hand-written rather than through VTK (libvtk9-dev): measured on Debian 12, VTK adds 792 MB
// of packages for readers that take a few hundred lines. The tests check our files with VTK.

#ifndef CGAL_SURFACE_PARTITIONING_IO_VTK_H
#define CGAL_SURFACE_PARTITIONING_IO_VTK_H

#include <CGAL/Surface_partitioning/IO/fe_model.h>
#include <CGAL/Surface_partitioning/IO/internal/file_scanner.h>

#include <zlib.h>

#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_partitioning {
namespace IO {

/// \cond SKIP_IN_MANUAL
namespace internal {

// VTK cell types -> shape and corner order (pixels and voxels are reordered to polygons/hexahedra).
inline bool vtk_cell_shape(long long type, std::size_t size, Element_shape& shape, std::vector<int>& corners)
{
  typedef Element_shape S;
  auto first = [&](S s, std::size_t n) { shape = s; corners.resize(n); for(std::size_t i = 0; i < n; ++i) corners[i] = int(i); return size >= n; };
  switch(type)
  {
    case 5: case 22: case 34: return first(S::TRIANGLE, 3);
    case 9: case 23: case 28: return first(S::QUADRILATERAL, 4);
    case 8: shape = S::QUADRILATERAL; corners = {0, 1, 3, 2}; return size == 4;
    case 7: shape = S::POLYGON; corners.resize(size); for(std::size_t i = 0; i < size; ++i) corners[i] = int(i); return size >= 3;
    case 10: case 24: return first(S::TETRAHEDRON, 4);
    case 12: case 25: case 29: return first(S::HEXAHEDRON, 8);
    case 11: shape = S::HEXAHEDRON; corners = {0, 1, 3, 2, 4, 5, 7, 6}; return size == 8;
    case 13: case 26: case 32: return first(S::PRISM, 6);
    case 14: case 27: return first(S::PYRAMID, 5);
    default: return false;
  }
}

// Cells given as (offsets, connectivity, types); points already in the model.
inline void add_vtk_cells(File_scanner& in, FE_model& m, const std::vector<long long>& offsets,
                          const std::vector<long long>& connectivity, const std::vector<long long>& types,
                          std::size_t first_point, long long first_id)
{
  if(offsets.size() != types.size() + 1) in.fail("the cell offsets and the cell types do not match");
  std::vector<int> corners;
  std::vector<std::size_t> nodes;
  for(std::size_t c = 0; c < types.size(); ++c)
  {
    const long long b = offsets[c], e = offsets[c + 1];
    if(b < 0 || e < b || std::size_t(e) > connectivity.size()) in.fail("cell " + std::to_string(c) + " has bad offsets");
    Element_shape shape;
    if(!vtk_cell_shape(types[c], std::size_t(e - b), shape, corners))
    {
      if(types[c] == 1 || types[c] == 2 || types[c] == 3 || types[c] == 4 || types[c] == 21 || types[c] == 6)
      { ++m.number_of_ignored_elements; continue; } // vertices, lines, strips
      in.fail("cell " + std::to_string(c) + " has unsupported type " + std::to_string(types[c]) + " or a wrong size");
    }
    nodes.clear();
    for(int k : corners)
    {
      const long long v = connectivity[std::size_t(b) + std::size_t(k)];
      if(v < 0 || std::size_t(v) + first_point >= m.nodes.size())
        in.fail("cell " + std::to_string(c) + " uses point " + std::to_string(v) + ", out of range");
      nodes.push_back(std::size_t(v) + first_point);
    }
    m.add_element(shape, first_id + (long long)c, nodes);
  }
}

// ---- legacy .vtk ------------------------------------------------------------

inline std::size_t vtk_type_size(const std::string& t)
{
  if(t == "float" || t == "int" || t == "unsigned_int" || t == "vtktypeint32" || t == "vtktypeuint32") return 4;
  if(t == "double" || t == "long" || t == "unsigned_long" || t == "vtktypeint64" || t == "vtktypeuint64" || t == "vtkidtype") return 8;
  if(t == "short" || t == "unsigned_short") return 2;
  if(t == "char" || t == "unsigned_char" || t == "bit") return 1;
  return 0;
}

template <typename T>
std::vector<T> read_legacy_values(File_scanner& in, bool binary, const std::string& type, std::size_t n)
{
  std::vector<T> v;
  const std::size_t size = vtk_type_size(type);
  if(size == 0 || type == "bit") in.fail("unsupported data type '" + type + "'");
  if(n > in.remaining() / (binary ? size : 2) + 1) in.fail("declares " + std::to_string(n) + " values, more than the file can hold");
  v.reserve(n);
  if(!binary)
  {
    for(std::size_t i = 0; i < n; ++i)
      v.push_back(std::is_floating_point<T>::value ? T(in.real("a value")) : T(in.integer("a value")));
    return v;
  }
  in.skip_line(); // binary data start on the line after the keyword
  const bool swap = host_is_little_endian(); // legacy binary is big-endian
  const bool is_float = type == "float" || type == "double";
  const bool is_unsigned = type.find("unsigned") != std::string::npos || type.find("uint") != std::string::npos;
  for(std::size_t i = 0; i < n; ++i)
  {
    double d = 0.;
    long long l = 0;
    if(is_float) d = size == 4 ? double(in.binary<float>(swap, "a value")) : in.binary<double>(swap, "a value");
    else if(size == 8) l = in.binary<std::int64_t>(swap, "a value");
    else if(size == 4) l = is_unsigned ? (long long)in.binary<std::uint32_t>(swap, "a value") : in.binary<std::int32_t>(swap, "a value");
    else if(size == 2) l = is_unsigned ? (long long)in.binary<std::uint16_t>(swap, "a value") : in.binary<std::int16_t>(swap, "a value");
    else l = is_unsigned ? (long long)in.binary<std::uint8_t>(swap, "a value") : in.binary<std::int8_t>(swap, "a value");
    v.push_back(is_float ? T(d) : T(l));
  }
  return v;
}

// The cells of a legacy file: "n size" then either n lists "k i0 .. ik-1" (up to 4.2), or,
// from 5.1, "OFFSETS type" and "CONNECTIVITY type" arrays of n and size values.
inline void read_legacy_cells(File_scanner& in, bool binary, bool version5, std::size_t n, std::size_t size,
                              std::vector<long long>& offsets, std::vector<long long>& connectivity)
{
  offsets.clear();
  connectivity.clear();
  if(version5)
  {
    if(in.token() != "OFFSETS") in.fail("expected OFFSETS (file version 5)");
    offsets = read_legacy_values<long long>(in, binary, in.token(), n);
    if(in.token() != "CONNECTIVITY") in.fail("expected CONNECTIVITY (file version 5)");
    connectivity = read_legacy_values<long long>(in, binary, in.token(), size);
    return;
  }
  const std::vector<long long> lists = read_legacy_values<long long>(in, binary, "int", size);
  offsets.push_back(0);
  for(std::size_t i = 0, c = 0; c < n; ++c)
  {
    if(i >= lists.size() || lists[i] < 0 || std::size_t(lists[i]) >= lists.size() - i) in.fail("cell " + std::to_string(c) + " overruns the cell list");
    connectivity.insert(connectivity.end(), lists.begin() + long(i) + 1, lists.begin() + long(i) + 1 + long(lists[i]));
    i += std::size_t(lists[i]) + 1;
    offsets.push_back((long long)connectivity.size());
  }
}

// ---- .vtu ---------------------------------------------------------------------

inline std::vector<unsigned char> base64_decode(File_scanner& in, const char* b, const char* e)
{
  static const std::array<int, 256> table = [] {
    std::array<int, 256> t;
    t.fill(-1);
    const char* a = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    for(int i = 0; i < 64; ++i) t[(unsigned char)a[i]] = i;
    return t;
  }();
  std::vector<unsigned char> out;
  out.reserve(std::size_t(e - b) * 3 / 4);
  unsigned int acc = 0;
  int bits = 0;
  for(const char* p = b; p < e; ++p)
  {
    const unsigned char c = (unsigned char)*p;
    if(c == '=') { acc = 0; bits = 0; continue; } // padding ends a group
    if(File_scanner::is_space(char(c))) continue;
    if(table[c] < 0) in.fail("malformed base64 data");
    acc = (acc << 6) | unsigned(table[c]);
    bits += 6;
    if(bits >= 8) { bits -= 8; out.push_back((unsigned char)((acc >> bits) & 0xff)); }
  }
  return out;
}

inline std::size_t base64_length(std::size_t bytes) { return (bytes + 2) / 3 * 4; }

struct Vtu_layout
{
  bool swap = false;
  std::size_t header_size = 4; // UInt32 or UInt64 block headers
  bool compressed = false;
};

inline std::uint64_t read_header_word(const Vtu_layout& l, const unsigned char* p)
{
  if(l.header_size == 4) { std::uint32_t v; std::memcpy(&v, p, 4); return l.swap ? File_scanner::byte_swapped(v) : v; }
  std::uint64_t v; std::memcpy(&v, p, 8); return l.swap ? File_scanner::byte_swapped(v) : v;
}

// Decodes one binary data block: [header][data]; the header is one byte count, or for
// compressed data [blocks, block size, last block size, compressed sizes...].
// `encoded`: base64 text (the header and the data are encoded separately, as VTK writes them).
inline std::vector<unsigned char> vtu_binary_block(File_scanner& in, const Vtu_layout& l, const char* b, const char* e, bool encoded,
                                                   std::size_t maximum_bytes)
{
  const std::size_t hs = l.header_size;
  if(encoded)
    while(b < e && File_scanner::is_space(*b)) ++b;
  std::vector<unsigned char> header, data;
  auto take = [&](std::size_t bytes) -> std::vector<unsigned char> { // from the start of the block
    if(encoded)
    {
      const std::size_t chars = base64_length(bytes);
      if(std::size_t(e - b) < chars) in.fail("truncated binary data");
      return base64_decode(in, b, b + chars);
    }
    if(std::size_t(e - b) < bytes) in.fail("truncated binary data");
    return std::vector<unsigned char>(b, b + bytes);
  };
  std::vector<std::uint64_t> words;
  if(!l.compressed)
  {
    header = take(hs);
    if(header.size() < hs) in.fail("truncated binary data header");
    const std::uint64_t n = read_header_word(l, header.data());
    if(n > maximum_bytes) in.fail("a binary data block declares more bytes than the file can hold");
    const char* d = b + (encoded ? base64_length(hs) : hs);
    if(encoded)
    {
      data = base64_decode(in, d, e);
      if(data.size() < n) { data = base64_decode(in, b, e); data.erase(data.begin(), data.begin() + long(hs)); } // header and data encoded together
    }
    else
    {
      if(std::size_t(e - d) < n) in.fail("truncated binary data");
      data.assign(d, d + n);
    }
    if(data.size() < n) in.fail("truncated binary data");
    data.resize(std::size_t(n));
    return data;
  }
  header = take(3 * hs);
  if(header.size() < 3 * hs) in.fail("truncated compressed data header");
  const std::uint64_t blocks = read_header_word(l, header.data());
  const std::uint64_t block_size = read_header_word(l, header.data() + hs);
  const std::uint64_t last_size = read_header_word(l, header.data() + 2 * hs);
  if(blocks > maximum_bytes / 8 + 1 || block_size > (std::uint64_t(1) << 32) || last_size > block_size)
    in.fail("malformed compressed data header");
  header = take((3 + std::size_t(blocks)) * hs);
  if(header.size() < (3 + blocks) * hs) in.fail("truncated compressed data header");
  std::uint64_t total_compressed = 0;
  for(std::size_t i = 0; i < blocks; ++i) total_compressed += read_header_word(l, header.data() + (3 + i) * hs);
  const std::uint64_t total = blocks == 0 ? 0 : (blocks - 1) * block_size + (last_size == 0 ? block_size : last_size);
  if(total > maximum_bytes * 1100 + (1u << 20)) in.fail("compressed data declares an implausible size");
  const char* d = b + (encoded ? base64_length((3 + std::size_t(blocks)) * hs) : (3 + std::size_t(blocks)) * hs);
  const std::vector<unsigned char> packed = encoded ? base64_decode(in, d, e)
                                                    : std::vector<unsigned char>(d, d + std::min<std::size_t>(std::size_t(e - d), total_compressed));
  if(packed.size() < total_compressed) in.fail("truncated compressed data");
  data.resize(std::size_t(total));
  std::size_t at = 0, out_at = 0;
  for(std::size_t i = 0; i < blocks; ++i)
  {
    const std::uint64_t c = read_header_word(l, header.data() + (3 + i) * hs);
    uLongf size = uLongf(i + 1 == blocks && last_size != 0 ? last_size : block_size);
    if(uncompress(data.data() + out_at, &size, packed.data() + at, uLong(c)) != Z_OK) in.fail("corrupt compressed data");
    at += std::size_t(c);
    out_at += std::size_t(size);
  }
  data.resize(out_at);
  return data;
}

inline std::string xml_attribute(const std::string& tag, const std::string& name)
{
  std::size_t p = 0;
  while((p = tag.find(name, p)) != std::string::npos)
  {
    const bool starts = p == 0 || File_scanner::is_space(tag[p - 1]);
    std::size_t q = p + name.size();
    while(q < tag.size() && File_scanner::is_space(tag[q])) ++q;
    if(starts && q < tag.size() && tag[q] == '=')
    {
      ++q;
      while(q < tag.size() && File_scanner::is_space(tag[q])) ++q;
      if(q < tag.size() && (tag[q] == '"' || tag[q] == '\''))
      {
        const std::size_t r = tag.find(tag[q], q + 1);
        if(r != std::string::npos) return tag.substr(q + 1, r - q - 1);
      }
    }
    p += name.size();
  }
  return "";
}

struct Vtu_array { std::string tag; const char* body_begin; const char* body_end; };

inline std::string vtu_type_name(const std::string& t)
{
  static const std::map<std::string, std::string> m{{"Float32", "float"}, {"Float64", "double"}, {"Int8", "char"}, {"UInt8", "unsigned_char"},
                                                    {"Int16", "short"}, {"UInt16", "unsigned_short"}, {"Int32", "vtktypeint32"},
                                                    {"UInt32", "vtktypeuint32"}, {"Int64", "vtktypeint64"}, {"UInt64", "vtktypeuint64"}};
  const auto it = m.find(t);
  return it == m.end() ? std::string() : it->second;
}

template <typename T>
std::vector<T> vtu_values(File_scanner& in, const Vtu_layout& l, const Vtu_array& a, const char* appended_begin,
                          const char* appended_end, bool appended_base64, std::size_t n)
{
  const std::string type = vtu_type_name(xml_attribute(a.tag, "type"));
  const std::size_t size = vtk_type_size(type);
  if(size == 0) in.fail("DataArray of unsupported type '" + xml_attribute(a.tag, "type") + "'");
  const std::string format = xml_attribute(a.tag, "format");
  std::vector<T> v;
  if(format == "ascii" || format.empty())
  {
    File_scanner s(std::string("DataArray"), a.body_begin, a.body_end);
    if(n > std::size_t(a.body_end - a.body_begin) / 2 + 1) in.fail("a DataArray holds fewer values than declared");
    v.reserve(n);
    try
    {
      for(std::size_t i = 0; i < n; ++i)
        v.push_back(std::is_floating_point<T>::value ? T(s.real("a value")) : T(s.integer("a value")));
    }
    catch(const Invalid_input& e) { in.fail(std::string("in a DataArray: ") + e.what()); }
    return v;
  }
  std::vector<unsigned char> bytes;
  const std::size_t maximum = n * size;
  if(format == "binary")
    bytes = vtu_binary_block(in, l, a.body_begin, a.body_end, true, maximum);
  else if(format == "appended")
  {
    if(appended_begin == nullptr) in.fail("appended DataArray without AppendedData");
    const std::string off = xml_attribute(a.tag, "offset");
    char* e = nullptr;
    const unsigned long long o = std::strtoull(off.c_str(), &e, 10);
    if(off.empty() || *e != '\0' || o > std::size_t(appended_end - appended_begin)) in.fail("bad appended data offset '" + off + "'");
    bytes = vtu_binary_block(in, l, appended_begin + o, appended_end, appended_base64, maximum);
  }
  else in.fail("DataArray format '" + format + "' is not supported");
  if(bytes.size() < n * size) in.fail("a DataArray holds fewer values than declared");
  v.reserve(n);
  const bool is_float = type == "float" || type == "double";
  const bool is_unsigned = type.find("unsigned") != std::string::npos || type.find("uint") != std::string::npos;
  for(std::size_t i = 0; i < n; ++i)
  {
    const unsigned char* p = bytes.data() + i * size;
    auto get = [&](auto sample) { decltype(sample) x; std::memcpy(&x, p, sizeof x); return l.swap ? File_scanner::byte_swapped(x) : x; };
    if(is_float) v.push_back(T(size == 4 ? double(get(float())) : get(double())));
    else if(size == 8) v.push_back(T(is_unsigned ? (long long)get(std::uint64_t()) : (long long)get(std::int64_t())));
    else if(size == 4) v.push_back(T(is_unsigned ? (long long)get(std::uint32_t()) : (long long)get(std::int32_t())));
    else if(size == 2) v.push_back(T(is_unsigned ? (long long)get(std::uint16_t()) : (long long)get(std::int16_t())));
    else v.push_back(T(is_unsigned ? (long long)get(std::uint8_t()) : (long long)get(std::int8_t())));
  }
  return v;
}

} // namespace internal
/// \endcond

/*!
 * \ingroup PkgSurfacePartitioningIO
 * \brief reads a legacy VTK file (`UNSTRUCTURED_GRID` cells or `POLYDATA` polygons), ASCII or
 * binary, file version up to 5.1. Node ids are point indices + 1, element ids cell indices + 1.
 * \throws Invalid_input naming the file and the problem
 */
inline FE_model read_vtk_legacy(const std::string& path)
{
  const std::string text = internal::read_whole_file(path);
  internal::File_scanner in(path, text);
  FE_model m;
  m.format = "vtk";
  const std::string magic = in.line();
  if(magic.compare(0, 22, "# vtk DataFile Version") != 0) in.fail("not a legacy VTK file (missing '# vtk DataFile Version')");
  const double version = std::atof(magic.c_str() + 22);
  in.line(); // title
  const std::string encoding = internal::upper_case(in.token());
  if(encoding != "ASCII" && encoding != "BINARY") in.fail("expected ASCII or BINARY, found '" + encoding.substr(0, 40) + "'");
  const bool binary = encoding == "BINARY";
  if(internal::upper_case(in.token()) != "DATASET") in.fail("expected DATASET");
  const std::string dataset = internal::upper_case(in.token());
  if(dataset != "UNSTRUCTURED_GRID" && dataset != "POLYDATA") in.fail("DATASET " + dataset.substr(0, 40) + " is not supported (UNSTRUCTURED_GRID and POLYDATA are)");
  std::vector<long long> offsets, connectivity, types;
  bool have_cells = false;
  for(;;)
  {
    const std::string keyword = internal::upper_case(in.token());
    if(keyword.empty() || keyword == "CELL_DATA" || keyword == "POINT_DATA" || keyword == "FIELD") break;
    if(keyword == "POINTS")
    {
      const std::size_t n = in.count("the point count");
      const std::string type = in.token();
      const std::vector<double> x = internal::read_legacy_values<double>(in, binary, type, 3 * n);
      for(std::size_t i = 0; i < n; ++i)
      {
        m.nodes.push_back({x[3 * i], x[3 * i + 1], x[3 * i + 2]});
        m.node_ids.push_back((long long)i + 1);
      }
    }
    else if(keyword == "CELLS" || keyword == "POLYGONS")
    {
      const std::size_t n = in.count("the cell count"), size = in.count("the cell list size");
      const bool v5 = version >= 5.0;
      internal::read_legacy_cells(in, binary, v5, v5 ? n : n, size, offsets, connectivity);
      if(v5 && offsets.empty()) in.fail("empty OFFSETS");
      if(keyword == "POLYGONS")
      {
        const std::size_t cells = offsets.size() - 1;
        types.assign(cells, 7);
        internal::add_vtk_cells(in, m, offsets, connectivity, types, 0, 1);
      }
      have_cells = true;
    }
    else if(keyword == "CELL_TYPES")
    {
      const std::size_t n = in.count("the cell type count");
      types = internal::read_legacy_values<long long>(in, binary, "int", n);
      if(!have_cells) in.fail("CELL_TYPES before CELLS");
      internal::add_vtk_cells(in, m, offsets, connectivity, types, 0, 1);
    }
    else if(keyword == "VERTICES" || keyword == "LINES" || keyword == "TRIANGLE_STRIPS")
    {
      const std::size_t n = in.count("the cell count"), size = in.count("the cell list size");
      internal::read_legacy_cells(in, binary, version >= 5.0, n, size, offsets, connectivity);
      m.number_of_ignored_elements += offsets.empty() ? 0 : offsets.size() - 1;
    }
    else if(keyword == "METADATA")
    {
      // ends with a blank line
      while(!in.at_end() && !in.line().empty()) {}
      while(!in.at_end() && !in.line().empty()) {}
    }
    else in.fail("unexpected keyword '" + keyword.substr(0, 40) + "'");
  }
  internal::check_finite_nodes(path, m);
  return m;
}

/// \cond SKIP_IN_MANUAL
namespace internal {

// The byte order, header size and compression of a .vtu file, from its <VTKFile> tag.
inline Vtu_layout vtu_layout_of(File_scanner& in, const std::string& text)
{
  const std::size_t root = text.find("<VTKFile");
  if(root == std::string::npos) in.fail("not a VTK XML file (no <VTKFile>)");
  const std::size_t root_end = text.find('>', root);
  if(root_end == std::string::npos) in.fail("malformed <VTKFile>");
  const std::string root_tag = text.substr(root, root_end - root);
  if(xml_attribute(root_tag, "type") != "UnstructuredGrid")
    in.fail("VTK XML type '" + xml_attribute(root_tag, "type") + "' is not supported (UnstructuredGrid is)");
  Vtu_layout layout;
  layout.swap = (xml_attribute(root_tag, "byte_order") == "BigEndian") == host_is_little_endian();
  layout.header_size = xml_attribute(root_tag, "header_type") == "UInt64" ? 8 : 4;
  const std::string compressor = xml_attribute(root_tag, "compressor");
  if(!compressor.empty() && compressor != "vtkZLibDataCompressor") in.fail("compressor " + compressor + " is not supported (zlib is)");
  layout.compressed = !compressor.empty();
  return layout;
}

} // namespace internal
/// \endcond

/*!
 * \ingroup PkgSurfacePartitioningIO
 * \brief reads a VTK XML unstructured grid (`.vtu`): data arrays in ASCII, base64 or appended
 * (raw or base64) form, uncompressed or zlib-compressed, any byte order and header type.
 * Node ids are point indices + 1, element ids cell indices + 1 (over all pieces).
 * \throws Invalid_input naming the file and the problem
 */
inline FE_model read_vtu(const std::string& path)
{
  const std::string text = internal::read_whole_file(path);
  internal::File_scanner in(path, text);
  FE_model m;
  m.format = "vtu";
  const internal::Vtu_layout layout = internal::vtu_layout_of(in, text);

  // Appended data: raw bytes after '_' up to the closing tag, or base64.
  const char* appended_begin = nullptr;
  const char* appended_end = nullptr;
  bool appended_base64 = false;
  const std::size_t app = text.find("<AppendedData");
  if(app != std::string::npos)
  {
    const std::size_t tag_end = text.find('>', app);
    if(tag_end == std::string::npos) in.fail("malformed <AppendedData>");
    appended_base64 = internal::xml_attribute(text.substr(app, tag_end - app), "encoding") == "base64";
    const std::size_t underscore = text.find('_', tag_end);
    if(underscore == std::string::npos) in.fail("AppendedData without its '_' mark");
    appended_begin = text.data() + underscore + 1;
    const std::size_t close = text.rfind("</AppendedData>");
    appended_end = text.data() + (close == std::string::npos || close < underscore ? text.size() : close);
  }
  const std::size_t body_limit = app == std::string::npos ? text.size() : app;

  auto find_array = [&](std::size_t from, std::size_t to, const std::string& name, bool by_name) -> internal::Vtu_array {
    std::size_t p = from;
    while((p = text.find("<DataArray", p)) != std::string::npos && p < to)
    {
      const std::size_t e = text.find('>', p);
      if(e == std::string::npos) in.fail("malformed <DataArray>");
      const std::string tag = text.substr(p, e - p);
      const bool self_closing = tag.back() == '/';
      const std::size_t close = self_closing ? e : text.find("</DataArray>", e);
      if(close == std::string::npos) in.fail("<DataArray> is not closed");
      // the data end at the first child element (VTK appends <InformationKey>s) or the closing tag
      const std::size_t body_end = self_closing ? e + 1 : std::min(close, text.find('<', e + 1));
      if(!by_name || internal::xml_attribute(tag, "Name") == name)
        return {tag, text.data() + e + 1, text.data() + body_end};
      p = e;
    }
    in.fail("missing DataArray " + name);
  };

  std::size_t piece = 0;
  long long first_id = 1;
  while((piece = text.find("<Piece", piece)) != std::string::npos && piece < body_limit)
  {
    const std::size_t piece_tag_end = text.find('>', piece);
    const std::size_t piece_end = text.find("</Piece>", piece);
    if(piece_tag_end == std::string::npos || piece_end == std::string::npos) in.fail("<Piece> is not closed");
    const std::string tag = text.substr(piece, piece_tag_end - piece);
    char* e = nullptr;
    const std::string np_s = internal::xml_attribute(tag, "NumberOfPoints"), nc_s = internal::xml_attribute(tag, "NumberOfCells");
    const unsigned long long np = std::strtoull(np_s.c_str(), &e, 10);
    if(np_s.empty() || *e != '\0') in.fail("bad NumberOfPoints '" + np_s + "'");
    const unsigned long long nc = std::strtoull(nc_s.c_str(), &e, 10);
    if(nc_s.empty() || *e != '\0') in.fail("bad NumberOfCells '" + nc_s + "'");
    if(np > text.size() || nc > text.size()) in.fail("declares more points or cells than the file can hold");
    const std::size_t points = text.find("<Points", piece), cells = text.find("<Cells", piece);
    if(points == std::string::npos || points > piece_end) in.fail("a piece without <Points>");
    if(cells == std::string::npos || cells > piece_end) in.fail("a piece without <Cells>");
    const std::size_t first_point = m.nodes.size();
    const std::vector<double> x = internal::vtu_values<double>(in, layout, find_array(points, piece_end, "", false),
                                                               appended_begin, appended_end, appended_base64, 3 * std::size_t(np));
    for(std::size_t i = 0; i < np; ++i)
    {
      m.nodes.push_back({x[3 * i], x[3 * i + 1], x[3 * i + 2]});
      m.node_ids.push_back((long long)m.node_ids.size() + 1);
    }
    const std::vector<long long> offs = internal::vtu_values<long long>(in, layout, find_array(cells, piece_end, "offsets", true),
                                                                        appended_begin, appended_end, appended_base64, std::size_t(nc));
    const std::size_t nconn = offs.empty() ? 0 : std::size_t(std::max<long long>(0, offs.back()));
    if(nconn > text.size() * 8) in.fail("the cell offsets are implausible");
    const std::vector<long long> conn = internal::vtu_values<long long>(in, layout, find_array(cells, piece_end, "connectivity", true),
                                                                        appended_begin, appended_end, appended_base64, nconn);
    const std::vector<long long> types = internal::vtu_values<long long>(in, layout, find_array(cells, piece_end, "types", true),
                                                                         appended_begin, appended_end, appended_base64, std::size_t(nc));
    std::vector<long long> offsets{0};
    offsets.insert(offsets.end(), offs.begin(), offs.end());
    internal::add_vtk_cells(in, m, offsets, conn, types, first_point, first_id);
    first_id += (long long)nc;
    piece = piece_end;
  }
  if(m.nodes.empty() && m.element_shapes.empty()) in.fail("no <Piece> with points");
  internal::check_finite_nodes(path, m);
  return m;
}

/*!
 * \ingroup PkgSurfacePartitioningIO
 * \brief the per-cell and per-point arrays written next to the patches by `write_vtu()`.
 */
struct Vtu_fields
{
  std::vector<std::pair<std::string, std::vector<long>>> cell_integers;   ///< e.g. `patch`, `g1_patch`
  std::vector<std::pair<std::string, std::vector<double>>> cell_reals;    ///< e.g. `mean_curvature`
  std::vector<std::pair<std::string, std::vector<double>>> point_reals;   ///< e.g. `k1`, `k2`
};

/*!
 * \ingroup PkgSurfacePartitioningIO
 * \brief writes a polygonal surface as an ASCII `.vtu` unstructured grid (triangles, quads,
 * polygons) with the given cell and point arrays. Non-finite reals are written as `nan`.
 */
inline void write_vtu(std::ostream& out, const std::vector<std::array<double, 3>>& points,
                      const std::vector<std::vector<std::size_t>>& faces, const Vtu_fields& fields)
{
  out.precision(17);
  auto real = [&out](double x) { if(std::isfinite(x)) out << x; else out << "nan"; };
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
      << "  <UnstructuredGrid>\n    <Piece NumberOfPoints=\"" << points.size() << "\" NumberOfCells=\"" << faces.size() << "\">\n";
  auto data_array = [&out](const char* type, const std::string& name, const auto& values, auto write_value) {
    out << "        <DataArray type=\"" << type << "\" Name=\"" << name << "\" format=\"ascii\">\n";
    for(const auto& x : values) { write_value(x); out << '\n'; }
    out << "        </DataArray>\n";
  };
  auto integer = [&out](long x) { out << x; };
  out << "      <PointData>\n";
  for(const auto& a : fields.point_reals) data_array("Float64", a.first, a.second, real);
  out << "      </PointData>\n      <CellData>\n";
  for(const auto& a : fields.cell_integers) data_array("Int32", a.first, a.second, integer);
  for(const auto& a : fields.cell_reals) data_array("Float64", a.first, a.second, real);
  out << "      </CellData>\n      <Points>\n        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for(const auto& p : points) out << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  out << "        </DataArray>\n      </Points>\n      <Cells>\n        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for(const auto& f : faces)
  {
    for(std::size_t i = 0; i < f.size(); ++i) out << (i ? " " : "") << f[i];
    out << '\n';
  }
  out << "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  std::size_t offset = 0;
  for(const auto& f : faces) { offset += f.size(); out << offset << '\n'; }
  out << "        </DataArray>\n        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for(const auto& f : faces) out << (f.size() == 3 ? 5 : f.size() == 4 ? 9 : 7) << '\n';
  out << "        </DataArray>\n      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
}

} // namespace IO
} // namespace Surface_partitioning
} // namespace CGAL

#endif // CGAL_SURFACE_PARTITIONING_IO_VTK_H
