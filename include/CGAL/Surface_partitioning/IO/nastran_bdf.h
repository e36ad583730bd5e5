// Copyright (c) 2026 The Surface_partitioning authors.
// This file is part of Surface_partitioning, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Nastran bulk data (`.bdf`, `.nas`, `.dat`, `.fem`): reading GRID and the shell and solid
// element cards (corner nodes only) in small-field, large-field and free-field form, and
// writing a surface mesh with one PSHELL property per patch, or a solid model with one SET1
// of elements per patch.

#ifndef CGAL_SURFACE_PARTITIONING_IO_NASTRAN_BDF_H
#define CGAL_SURFACE_PARTITIONING_IO_NASTRAN_BDF_H

#include <CGAL/Surface_partitioning/IO/fe_model.h>
#include <CGAL/Surface_partitioning/IO/internal/file_scanner.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdlib>
#include <map>
#include <ostream>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace CGAL {
namespace Surface_partitioning {
namespace IO {

/// \cond SKIP_IN_MANUAL
namespace internal {

// The element cards read: the fields before the grids (EID, PID), the grids it must have and
// may have, and the shape of its corners (the first grids).
struct Nastran_element { Element_shape shape; std::size_t required_grids, maximum_grids; };
inline const Nastran_element* nastran_element(const std::string& card)
{
  typedef Element_shape S;
  static const std::map<std::string, Nastran_element> cards{
    {"CTRIA3", {S::TRIANGLE, 3, 3}}, {"CTRIAR", {S::TRIANGLE, 3, 3}}, {"CTRIA6", {S::TRIANGLE, 3, 6}},
    {"CQUAD4", {S::QUADRILATERAL, 4, 4}}, {"CQUADR", {S::QUADRILATERAL, 4, 4}}, {"CQUAD8", {S::QUADRILATERAL, 4, 8}},
    {"CTETRA", {S::TETRAHEDRON, 4, 10}}, {"CPENTA", {S::PRISM, 6, 15}}, {"CPYRAM", {S::PYRAMID, 5, 13}},
    {"CHEXA", {S::HEXAHEDRON, 8, 20}}};
  const auto it = cards.find(card);
  return it == cards.end() ? nullptr : &it->second;
}

// Element cards of other kinds (0-D, 1-D, rigid, axisymmetric): skipped and counted.
inline bool is_other_nastran_element(const std::string& card)
{
  static const std::set<std::string> cards{
    "CBAR", "CBEAM", "CBEND", "CBUSH", "CBUSH1D", "CROD", "CONROD", "CTUBE", "CVISC", "CGAP", "CFAST", "CWELD",
    "CELAS1", "CELAS2", "CELAS3", "CELAS4", "CDAMP1", "CDAMP2", "CDAMP3", "CDAMP4", "CMASS1", "CMASS2", "CMASS3",
    "CMASS4", "CONM1", "CONM2", "CSHEAR", "CQUAD", "CQUADX", "CTRIAX", "CTRIAX6", "CTRAX3", "CTRAX6", "CQUADX4",
    "CQUADX8", "CTRIA3K", "PLOTEL", "RBAR", "RBE1", "RBE2", "RBE3", "RROD", "RSPLINE"};
  return cards.count(card) != 0;
}

// One card: its name (upper case, without the large-field '*'), its data fields (fields 2-9
// of the first line and of each continuation, blanks kept as ""), views into the text of the
// file it is in, and the line it starts on.
struct Nastran_card
{
  std::string name;
  std::vector<std::string_view> fields;
  const std::string* file = nullptr;
  std::size_t line = 0;
};

inline std::string_view trimmed(std::string_view s)
{
  while(!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while(!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

// The fields of one line: [0] is field 1 (the name or a continuation mark), then the data
// fields. Free field when the line has a comma; fixed field of 8 characters, or of 16 when
// field 1 ends with '*' (large field). A free-field line stands for fields 1-10: blanks after
// its last comma, and field 10 (the continuation mark) dropped.
inline void nastran_line_fields(std::string_view line, std::vector<std::string_view>& f)
{
  f.clear();
  if(line.find(',') != std::string_view::npos)
  {
    for(std::size_t from = 0;;)
    {
      const std::size_t comma = line.find(',', from);
      f.push_back(trimmed(line.substr(from, comma == std::string_view::npos ? std::string_view::npos : comma - from)));
      if(comma == std::string_view::npos) break;
      from = comma + 1;
    }
    const bool large = !f[0].empty() && f[0].back() == '*';
    f.resize(large ? 5 : 9);
    return;
  }
  auto column = [&](std::size_t from, std::size_t width) {
    return from >= line.size() ? std::string_view() : trimmed(line.substr(from, width));
  };
  f.push_back(column(0, 8));
  const bool large = !f[0].empty() && f[0].back() == '*';
  const std::size_t width = large ? 16 : 8, count = large ? 4 : 8;
  for(std::size_t k = 0; k < count; ++k) f.push_back(column(8 + k * width, width));
}

// Reads the cards of a bulk data file and the files it INCLUDEs (relative to it), in order,
// and gives each to `on_card` once its continuation lines are read. One card object is
// reused and its fields are views into the file's text: a 2M-element file is read without
// a string per field (3.1 s -> 0.9 s to parse the 2M-face part's 190 MB .bdf).
template <typename On_card>
class Nastran_deck
{
public:
  explicit Nastran_deck(On_card& on_card) : m_on_card(on_card) {}

  void read(const std::string& path, int depth = 0, const std::string& included_from = std::string())
  {
    if(depth > 16) throw Invalid_input(path + ": INCLUDE nested more than 16 deep (a loop?)");
    if(depth > 0) check_included_file(path, included_from);
    const File_bytes bytes(path); // mapped: no copy of a 190 MB file
    const std::string_view all(bytes.data(), bytes.size());
    static const std::string begin_bulk = "BEGIN BULK";
    const bool has_bulk_section =
      std::search(all.begin(), all.end(), begin_bulk.begin(), begin_bulk.end(), [](char a, char b) {
        return std::toupper((unsigned char)a) == b;
      }) != all.end();
    bool in_bulk = !has_bulk_section || depth > 0;
    std::size_t line_number = 0;
    for(std::size_t at = 0; at < all.size() && !m_ended;)
    {
      std::size_t end = all.find('\n', at);
      if(end == std::string_view::npos) end = all.size();
      std::string_view line = all.substr(at, end - at);
      at = end + 1;
      ++line_number;
      const std::size_t comment = line.find('$');
      if(comment != std::string_view::npos) line = line.substr(0, comment);
      while(!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t')) line.remove_suffix(1);
      const std::size_t first = line.find_first_not_of(" \t");
      if(first == std::string_view::npos) continue;
      auto starts_with = [&](const char* word) {
        for(std::size_t i = 0; word[i] != '\0'; ++i)
          if(first + i >= line.size() || std::toupper((unsigned char)line[first + i]) != word[i]) return false;
        return true;
      };
      if(line[first] == 'B' || line[first] == 'b' || !in_bulk)
      {
        if(starts_with("BEGIN BULK")) { in_bulk = true; continue; }
        if(!in_bulk) continue;
      }
      if(line[first] == 'E' || line[first] == 'e')
        if(starts_with("ENDDATA")) { m_ended = true; break; }
      if(line[first] == 'I' || line[first] == 'i')
        if(starts_with("INCLUDE"))
        {
          finish_card();
          const std::string_view t = trimmed(line);
          const std::size_t a = t.find('\''), b = t.rfind('\'');
          const std::string name(a != std::string_view::npos && b > a ? t.substr(a + 1, b - a - 1) : trimmed(t.substr(7)));
          if(name.empty()) throw Invalid_input(path + ": line " + std::to_string(line_number) + ": INCLUDE without a file name");
          const std::size_t slash = path.find_last_of('/');
          read(name[0] == '/' || slash == std::string::npos ? name : path.substr(0, slash + 1) + name, depth + 1,
               path + ": line " + std::to_string(line_number));
          continue;
        }
      nastran_line_fields(line, m_fields);
      const std::string_view mark = m_fields[0];
      if(mark.empty() || mark[0] == '+' || mark[0] == '*')
      {
        if(!m_open)
          throw Invalid_input(path + ": line " + std::to_string(line_number) + ": a continuation line before any card");
        m_card.fields.insert(m_card.fields.end(), m_fields.begin() + 1, m_fields.end());
        continue;
      }
      finish_card();
      m_card.name.assign(mark.data(), mark.size());
      for(char& c : m_card.name) c = char(std::toupper((unsigned char)c));
      if(!m_card.name.empty() && m_card.name.back() == '*') m_card.name.pop_back();
      m_card.fields.assign(m_fields.begin() + 1, m_fields.end());
      m_card.file = &path;
      m_card.line = line_number;
      m_open = true;
    }
    finish_card(); // before `bytes`, which the fields view, go
  }

private:
  void finish_card()
  {
    if(m_open) m_on_card(m_card);
    m_open = false;
  }

  On_card& m_on_card;
  Nastran_card m_card;
  std::vector<std::string_view> m_fields;
  bool m_open = false, m_ended = false;
};

// Nastran reals: "1.5", "-2.E3", "1.5+3" (= 1.5E+3), "-2.-4", "1.D3"; integers too.
inline bool nastran_real(std::string_view field, double& v)
{
  if(field.empty()) return false;
  const auto r = std::from_chars(field.data(), field.data() + field.size(), v);
  if(r.ec == std::errc() && r.ptr == field.data() + field.size()) return true;
  std::string s(field); // the forms from_chars does not take
  for(char& c : s) if(c == 'D' || c == 'd') c = 'E';
  for(std::size_t i = 1; i < s.size(); ++i)
    if((s[i] == '+' || s[i] == '-') && s[i - 1] != 'E' && s[i - 1] != 'e') { s.insert(i, "E"); break; }
  char* e = nullptr;
  v = std::strtod(s.c_str(), &e);
  return *e == '\0';
}

inline bool nastran_integer(std::string_view field, long long& v)
{
  if(!field.empty() && field[0] == '+') field.remove_prefix(1);
  const auto r = std::from_chars(field.data(), field.data() + field.size(), v);
  return !field.empty() && r.ec == std::errc() && r.ptr == field.data() + field.size();
}

} // namespace internal
/// \endcond

/*!
 * \ingroup PkgSurfacePartitioningIO
 * \brief reads the nodes and elements of a Nastran bulk data file: `GRID`; the shells
 * `CTRIA3`, `CTRIAR`, `CTRIA6`, `CQUAD4`, `CQUADR`, `CQUAD8` and the solids `CTETRA`,
 * `CPENTA`, `CPYRAM`, `CHEXA`, keeping their corner nodes. Small-field, large-field (`GRID*`
 * with `*` continuations) and free-field (comma) cards, continuation lines, `$` comments,
 * `BEGIN BULK` / `ENDDATA` and `INCLUDE` (relative to the including file) are read. Other
 * element cards (bars, springs, masses, rigid elements, ...) are skipped, counted in
 * `number_of_ignored_elements` and named in `ignored_element_types`; other cards are skipped.
 * The elements' property ids (PID; a blank one is the element id) are kept in `element_groups`.
 * \throws Invalid_input naming the file, the line and the problem: a grid in a coordinate
 * system other than the basic one (`CP`), a card with too few grids, a malformed number, an
 * id given twice, an element on an undefined grid, a missing `INCLUDE`d file
 */
inline FE_model read_nastran_bdf(const std::string& path)
{
  FE_model m;
  m.format = "bdf";
  internal::Elements_by_node_id elements;
  std::set<std::string> ignored_types;
  auto on_card = [&](const internal::Nastran_card& c) {
    auto fail = [&](const std::string& what) {
      throw Invalid_input(*c.file + ": line " + std::to_string(c.line) + ": " + c.name + ": " + what);
    };
    auto field = [&](std::size_t k) { return k < c.fields.size() ? c.fields[k] : std::string_view(); };
    auto integer = [&](std::size_t k, const char* what) {
      long long v = 0;
      if(!internal::nastran_integer(field(k), v))
        fail(std::string("malformed or missing ") + what + " '" + std::string(field(k).substr(0, 16)) + "'");
      return v;
    };
    if(c.name == "GRID")
    {
      const long long id = integer(0, "grid id");
      const std::string_view cp = field(1);
      long long system = 0;
      if(!cp.empty() && (!internal::nastran_integer(cp, system) || system != 0))
        fail("grid " + std::to_string(id) + " is given in coordinate system " + std::string(cp) +
             "; only the basic system (CP blank or 0) is supported");
      std::array<double, 3> x{0., 0., 0.};
      for(std::size_t k = 0; k < 3; ++k)
      {
        const std::string_view s = field(2 + k);
        if(s.empty()) continue; // a blank coordinate is 0
        if(!internal::nastran_real(s, x[k]))
          fail("grid " + std::to_string(id) + ": malformed coordinate '" + std::string(s.substr(0, 16)) + "'");
        if(!std::isfinite(x[k])) fail("grid " + std::to_string(id) + ": non-finite coordinate '" + std::string(s) + "'");
      }
      m.node_ids.push_back(id);
      m.nodes.push_back(x);
    }
    else if(const internal::Nastran_element* e = internal::nastran_element(c.name))
    {
      const long long id = integer(0, "element id");
      const long long pid = field(1).empty() ? id : integer(1, "property id"); // a blank PID is the element id
      std::size_t grids = 0;
      while(grids < e->maximum_grids && !field(2 + grids).empty()) ++grids;
      if(grids < e->required_grids)
        fail("element " + std::to_string(id) + " has " + std::to_string(grids) + " grids, " + std::to_string(e->required_grids) +
             " needed (a truncated card?)");
      long long corners[8];
      for(std::size_t j = 0; j < corner_count(e->shape); ++j) corners[j] = integer(2 + j, "grid id");
      elements.add(e->shape, id, corners);
      m.element_groups.push_back(pid);
    }
    else if(internal::is_other_nastran_element(c.name))
    {
      ++m.number_of_ignored_elements;
      ignored_types.insert(c.name);
    }
  };
  internal::Nastran_deck<decltype(on_card)> deck(on_card);
  deck.read(path);
  m.ignored_element_types.assign(ignored_types.begin(), ignored_types.end());
  elements.add_to(m, path, "grid");
  return m;
}

/*!
 * \ingroup PkgSurfacePartitioningIO
 * \brief writes a partitioned mesh as Nastran bulk data, ids kept: `GRID*` in large field (16
 * characters: coordinates keep 9 significant digits), the other cards in small field. For a surface mesh, each element
 * (`CTRIA3` or `CQUAD4`) has the property `PID = patch + 1`, with one `PSHELL` per patch (and
 * one placeholder `MAT1`), so that a pre-processor picks a patch by its property. For a solid
 * model, the solid elements keep their property ids (`element_groups`, one `PSOLID` each), and
 * each patch is a `SET1` of id `patch + 1` listing the elements with a face on it.
 * \throws Invalid_input for polygons of more than 4 corners
 */
inline void write_nastran_patches(std::ostream& out, const FE_model& model, bool solid_model,
                                  const std::vector<long long>& face_element_ids, const std::vector<long>& patch)
{
  // GRID in large field (16 characters: 9 significant digits), the rest in small field, the
  // form that every reader takes (meshio reads large fields on GRID* only)
  auto write_card = [&](const std::string& card, const std::vector<std::string>& fields, bool large) {
    const std::size_t width = large ? 16 : 8, per_line = large ? 4 : 8;
    std::string line = large ? card + "*" : card;
    line.resize(8, ' ');
    for(std::size_t k = 0; k < fields.size(); ++k)
    {
      if(k > 0 && k % per_line == 0)
      {
        out << line << "\n";
        line = large ? "*" : "+";
        line.resize(8, ' ');
      }
      if(fields[k].size() > width)
        throw Invalid_input("Nastran: the field '" + fields[k] + "' of a " + card + " card is wider than " +
                            std::to_string(width) + " characters");
      line += std::string(width - fields[k].size(), ' ') + fields[k];
    }
    out << line << "\n";
  };
  auto large = [&](const std::string& card, const std::vector<std::string>& fields) { write_card(card, fields, true); };
  auto small = [&](const std::string& card, const std::vector<std::string>& fields) { write_card(card, fields, false); };
  auto text = [](double x) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.9g", x);
    std::string s(buffer);
    if(s.find_first_of(".eEn") == std::string::npos) s += "."; // a real, not an integer
    return s;
  };
  std::size_t patches = 0;
  for(long l : patch) patches = (std::max)(patches, std::size_t(l) + 1);
  out << "$ Surface_partitioning: " << (solid_model ? "one SET1 of elements per patch, id = patch + 1"
                                                    : "one PSHELL per patch, PID = patch + 1") << "\n";
  out << "BEGIN BULK\n";
  for(std::size_t n = 0; n < model.nodes.size(); ++n)
    large("GRID", {std::to_string(model.node_ids[n]), "", text(model.nodes[n][0]), text(model.nodes[n][1]),
                   text(model.nodes[n][2])});
  if(solid_model)
  {
    std::set<long long> properties;
    for(std::size_t e = 0; e < model.number_of_elements(); ++e)
    {
      const Element_shape s = model.element_shapes[e];
      if(!is_volume(s)) continue;
      const long long pid = model.element_groups.empty() ? 1 : model.element_groups[e];
      properties.insert(pid);
      std::vector<std::string> f{std::to_string(model.element_ids[e]), std::to_string(pid)};
      for(std::size_t i = model.element_start[e]; i < model.element_start[e + 1]; ++i)
        f.push_back(std::to_string(model.node_ids[model.element_nodes[i]]));
      small(s == Element_shape::TETRAHEDRON ? "CTETRA" : s == Element_shape::PRISM ? "CPENTA"
            : s == Element_shape::PYRAMID ? "CPYRAM" : "CHEXA", f);
    }
    for(long long pid : properties) small("PSOLID", {std::to_string(pid), "1"});
    std::vector<std::set<long long>> elements_of(patches);
    for(std::size_t f = 0; f < patch.size(); ++f) elements_of[std::size_t(patch[f])].insert(face_element_ids[f]);
    for(std::size_t p = 0; p < patches; ++p)
    {
      std::vector<std::string> f{std::to_string(p + 1)};
      for(long long e : elements_of[p]) f.push_back(std::to_string(e));
      small("SET1", f);
    }
  }
  else
  {
    for(std::size_t e = 0; e < model.number_of_elements(); ++e)
    {
      const std::size_t corners = model.element_start[e + 1] - model.element_start[e];
      if(corners > 4) throw Invalid_input("a Nastran mesh cannot hold polygons with more than 4 corners");
      std::vector<std::string> f{std::to_string(model.element_ids[e]), std::to_string(patch[e] + 1)};
      for(std::size_t i = model.element_start[e]; i < model.element_start[e + 1]; ++i)
        f.push_back(std::to_string(model.node_ids[model.element_nodes[i]]));
      small(corners == 3 ? "CTRIA3" : "CQUAD4", f);
    }
    for(std::size_t p = 0; p < patches; ++p) small("PSHELL", {std::to_string(p + 1), "1", "1."});
  }
  small("MAT1", {"1", "1.", "", "0.3"});
  out << "ENDDATA\n";
}

} // namespace IO
} // namespace Surface_partitioning
} // namespace CGAL

#endif // CGAL_SURFACE_PARTITIONING_IO_NASTRAN_BDF_H
