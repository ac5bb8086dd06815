// Defences of the reader against files that are broken or hostile, found by fuzzing:
// CGAL's readers trust the counts a file announces (they resize to an OFF header's
// counts and to a PLY list's size before reading a single element, and a PLY property
// line before any element line makes them write out of bounds). These checks bound
// every count by the file's size and vet the structure of a PLY header and body before
// CGAL reads the file, so a 30-byte file can neither exhaust memory nor crash the reader.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_UNTRUSTED_FILE_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_UNTRUSTED_FILE_H

#include <CGAL/IO/OFF/File_header_extended_OFF.h>
#include <CGAL/IO/PLY/PLY_reader.h>

#include <algorithm>

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_parameterization {
namespace internal {
namespace Cylindrical {

/// The size of the file being read, which bounds every count the readers act on; set
/// by `File_size_scope` for the duration of one read, unbounded otherwise.
inline std::size_t& file_size_bound()
{
  thread_local std::size_t bytes = (std::numeric_limits<std::size_t>::max)();
  return bytes;
}

struct File_size_scope
{
  explicit File_size_scope(std::size_t bytes) { file_size_bound() = bytes; }
  ~File_size_scope() { file_size_bound() = (std::numeric_limits<std::size_t>::max)(); }
  File_size_scope(const File_size_scope&) = delete;
  File_size_scope& operator=(const File_size_scope&) = delete;
};

/// Thrown when a reader asks for more elements than the file can describe.
struct Count_exceeds_file
{
  std::size_t count;
};

/// A `std::vector` that refuses to grow past one element per `BytesPerElement` bytes of
/// the file being read (see `File_size_scope`). The smallest encodings fix the ratios: a
/// vertex takes at least 3 bytes (three `uchar` in a binary PLY), a face or an index 1.
template <class T, std::size_t BytesPerElement>
class Bounded_vector : public std::vector<T>
{
  using Base = std::vector<T>;

public:
  using Base::Base;
  void resize(std::size_t n) { check(n); Base::resize(n); }
  void resize(std::size_t n, const T& value) { check(n); Base::resize(n, value); }
  void reserve(std::size_t n) { check(n); Base::reserve(n); }
  void push_back(const T& x) { check(this->size() + 1); Base::push_back(x); }
  void push_back(T&& x) { check(this->size() + 1); Base::push_back(std::move(x)); }
  template <class... Args>
  T& emplace_back(Args&&... args)
  {
    check(this->size() + 1);
    return Base::emplace_back(std::forward<Args>(args)...);
  }

private:
  static void check(std::size_t n)
  {
    if(n > file_size_bound() / BytesPerElement + 8)
      throw Count_exceeds_file{n};
  }
};

inline std::string lower_case_extension(const std::string& path)
{
  const std::size_t slash = path.find_last_of("/\\"), dot = path.find_last_of('.');
  if(dot == std::string::npos || (slash != std::string::npos && dot < slash))
    return std::string();
  std::string ext = path.substr(dot + 1);
  for(char& c : ext)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

/// True when a whitespace-separated token of the file is a number that is not finite
/// ("nan", "-inf", "1e999"): stream readers stop there, and the user deserves to know why.
inline bool has_non_finite_number_token(const std::string& path)
{
  std::ifstream in(path);
  std::string token;
  while(in >> token)
  {
    if(token.size() > 64)
      continue;
    const char* begin = token.c_str();
    char* end = nullptr;
    const double x = std::strtod(begin, &end);
    if(end != begin && *end == '\0' && !std::isfinite(x))
      return true;
  }
  return false;
}

/// The number of facet corners with a non-finite coordinate in a binary STL file (the
/// format stores raw floats, and CGAL's reader merges equal points in a `std::map`, which
/// a NaN breaks). 0 when the file is not a binary STL.
inline std::size_t binary_stl_non_finite_corners(const std::string& path, std::size_t bytes)
{
  std::ifstream in(path, std::ios::binary);
  char start[6] = {0, 0, 0, 0, 0, 0};
  in.read(start, 6);
  if(bytes < 84 || (std::strncmp(start, "solid", 5) == 0 && std::isspace(static_cast<unsigned char>(start[5]))))
    return 0;
  in.clear();
  in.seekg(80);
  std::uint32_t n = 0;
  in.read(reinterpret_cast<char*>(&n), 4);
  const std::size_t facets = (std::min<std::size_t>)(n, (bytes - 84) / 50);
  std::size_t bad = 0;
  char record[50];
  for(std::size_t f = 0; f < facets && in.read(record, 50); ++f)
    for(int k = 3; k < 12; ++k) // 3 normal floats, then 3 corners of 3 floats
    {
      float x;
      std::memcpy(&x, record + 4 * k, 4);
      if(!std::isfinite(x))
        ++bad;
    }
  return bad;
}

/// Vets the counts of an OFF header (ASCII or BINARY) before CGAL 5.5 reads it, and
/// returns what is wrong with them ("truncated or corrupt OFF file (...)"), or an empty
/// string. CGAL's header scanner estimates
/// the halfedges as `int(2.1 * (vertices + facets + 10))`, undefined behaviour once the
/// counts pass a billion, doubles the edge count as an `int`, and takes a negative
/// vertex count for a huge one: refuse any count that is negative or more than the file
/// can hold, and an edge count of a billion or more.
inline std::string check_off_header(const std::string& path, std::size_t bytes)
{
  // The steps of CGAL's header scanner, character by character, up to the counts.
  std::ifstream in(path, std::ios::binary);
  char c = 0;
  while((in >> c) && c == '#')
    in >> CGAL::skip_until_EOL;
  if(!in)
    return std::string();
  std::string keyword(1, c);
  while(keyword.size() < 41 && in.get(c) && std::isalnum(static_cast<unsigned char>(c)))
    keyword += c;
  if(keyword.size() < 3 || keyword.compare(keyword.size() - 3, 3, "OFF") != 0)
    return std::string(); // not an OFF header: CGAL's reader refuses it by itself
  const bool dimensional = keyword.size() >= 4 && keyword[keyword.size() - 4] == 'n';
  const int number_of_counts = dimensional ? 4 : 3;
  std::vector<long long> counts;
  in >> CGAL::skip_comment_OFF >> c;
  if(!in)
    return std::string();
  if(std::isdigit(static_cast<unsigned char>(c)))
  {
    in.putback(c);
    for(int k = 0; k < number_of_counts; ++k)
    {
      long long x = 0;
      if(!(in >> x))
        break;
      counts.push_back(x);
    }
  }
  else
  {
    std::string word(1, c);
    while(word.size() < 41 && in.get(c) && std::isalnum(static_cast<unsigned char>(c)))
      word += c;
    if(word != "BINARY")
      return std::string();
    if(c != '\n')
      in >> CGAL::skip_until_EOL;
    for(int k = 0; k < number_of_counts; ++k)
    {
      unsigned char b[4];
      if(!in.read(reinterpret_cast<char*>(b), 4))
        break;
      counts.push_back(static_cast<boost::int32_t>((std::uint32_t(b[0]) << 24) | (std::uint32_t(b[1]) << 16) |
                                                   (std::uint32_t(b[2]) << 8) | std::uint32_t(b[3])));
    }
  }
  if(dimensional && !counts.empty())
    counts.erase(counts.begin()); // the dimension
  // a vertex takes at least 6 bytes ("0 0 0\n"; 12 in binary), a facet 2 ("0\n"; 4)
  const char* names[2] = {"vertices", "facets"};
  const std::size_t smallest[2] = {6, 2};
  for(std::size_t k = 0; k < counts.size() && k < 2; ++k)
    if(counts[k] < 0 || static_cast<unsigned long long>(counts[k]) > bytes / smallest[k] + 1)
      return "truncated or corrupt OFF file (its header announces " + std::to_string(counts[k]) + " " + names[k] +
             ", more than its " + std::to_string(bytes) + " bytes can hold)";
  // the edges are only an estimate of the halfedges, doubled as an int by CGAL
  if(counts.size() > 2 && (counts[2] >= (1ll << 30) || counts[2] <= -(1ll << 30)))
    return "truncated or corrupt OFF file (its header announces " + std::to_string(counts[2]) + " edges)";
  return std::string();
}

/// What `read_ascii_off()` made of a file.
enum class Off_reading
{
  Read,          ///< points and polygons filled
  Malformed,     ///< not a valid (or a truncated) OFF file; the message says where
  Non_finite,    ///< a coordinate is NaN or infinite; the message says which vertex
  Not_handled    ///< a variant left to CGAL's reader (BINARY)
};

/// A number for a message: "-1", "1.5", "1e+30", "nan".
inline std::string number_text(double x)
{
  std::ostringstream out;
  out.precision(17);
  out << x;
  return out.str();
}

/// \brief reads an ASCII OFF file (keywords `OFF`, `COFF`, `NOFF`, `STOFF`, `4OFF` and
/// their combinations) into a polygon soup, strictly, with the line structure of CGAL's
/// scanner: one vertex or facet per line, `#` comments, the rest of a line (colors,
/// normals, texture coordinates) ignored.
///
/// CGAL 5.5's scanner converts each facet entry with `static_cast<std::size_t>` of a
/// double and each color with `static_cast<unsigned char>`: undefined behaviour for a
/// negative, huge or NaN entry, which corrupt files hold. This reader checks every
/// entry (sizes and indices integers in range, coordinates finite) and says at which
/// line a file goes wrong; it is also several times faster on large files.
template <class Point, class PointRange, class PolygonRange>
Off_reading read_ascii_off(const std::string& path, std::size_t bytes, PointRange& points, PolygonRange& polygons,
                           std::string& message)
{
  std::string text;
  {
    std::ifstream in(path, std::ios::binary);
    text.resize(bytes);
    in.read(&text[0], static_cast<std::streamsize>(bytes));
    text.resize(static_cast<std::size_t>(in.gcount()));
  }
  const char* at = text.data();
  const char* const end = text.data() + text.size();
  std::size_t line = 1;
  auto fail = [&](const std::string& why) {
    message = "not a valid OFF file (line " + std::to_string(line) + ": " + why + ")";
    return Off_reading::Malformed;
  };
  auto blank = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
  // Skips blanks, newlines and comments up to the next content.
  auto skip_to_content = [&]() {
    while(at < end)
    {
      if(*at == '\n')
        ++line, ++at;
      else if(blank(*at))
        ++at;
      else if(*at == '#')
        while(at < end && *at != '\n')
          ++at;
      else
        break;
    }
  };
  // The content of the current line up to its comment; `at` moves to the line's end.
  auto take_line = [&]() {
    const char* begin = at;
    while(at < end && *at != '\n' && *at != '#')
      ++at;
    const char* stop = at;
    while(at < end && *at != '\n')
      ++at;
    return std::make_pair(begin, stop);
  };
  // The next whitespace-separated token of [p, stop) as a double; false when there is
  // none or it is not a number.
  auto number = [&blank](const char*& p, const char* stop, double& x) {
    while(p < stop && blank(*p))
      ++p;
    const char* token = p;
    while(p < stop && !blank(*p))
      ++p;
    if(token == p || p - token > 64)
      return false;
    // std::from_chars is several times faster than strtod; tokens it does not take
    // whole (a leading '+', hexadecimal) go to strtod, which reads what CGAL reads.
    const std::from_chars_result fast = std::from_chars(token, p, x);
    if(fast.ec == std::errc() && fast.ptr == p)
      return true;
    char word[72];
    std::memcpy(word, token, std::size_t(p - token));
    word[p - token] = '\0';
    char* parsed = nullptr;
    x = std::strtod(word, &parsed);
    return parsed != word && *parsed == '\0';
  };
  auto is_count = [](double x, double limit) { return x >= 0 && x <= limit && x == std::floor(x); };

  skip_to_content();
  const char* keyword_begin = at;
  while(at < end && std::isalnum(static_cast<unsigned char>(*at)))
    ++at;
  const std::string keyword(keyword_begin, at);
  bool homogeneous = false;
  {
    std::size_t k = 0;
    if(keyword.compare(0, 2, "ST") == 0)
      k += 2;
    if(k < keyword.size() && keyword[k] == 'C')
      ++k;
    if(k < keyword.size() && keyword[k] == 'N')
      ++k;
    if(k < keyword.size() && keyword[k] == '4')
      homogeneous = true, ++k;
    if(k < keyword.size() && keyword[k] == 'n') // CGAL 5.5 reads past its buffers there
      return fail("n-dimensional OFF ('" + keyword.substr(0, 32) + "') is not supported");
    if(keyword.compare(k, std::string::npos, "OFF") != 0)
      return fail(keyword.empty() ? std::string("no OFF keyword")
                                  : "unknown keyword '" + keyword.substr(0, 32) + "'");
  }
  skip_to_content();
  if(end - at >= 6 && std::strncmp(at, "BINARY", 6) == 0)
    return Off_reading::Not_handled;
  double counts[3];
  for(double& count : counts)
  {
    skip_to_content();
    const char* stop = at;
    while(stop < end && !blank(*stop) && *stop != '#')
      ++stop;
    if(!number(at, stop, count) || !is_count(count, 1e18))
      return fail("the header needs the numbers of vertices, facets and edges");
  }
  // a vertex takes at least 6 bytes ("0 0 0\n"), a facet 2 ("0\n")
  if(counts[0] > double(bytes / 6 + 1) || counts[1] > double(bytes / 2 + 1))
  {
    message = "truncated or corrupt OFF file (its header announces " + number_text(counts[0]) + " vertices and " +
              number_text(counts[1]) + " facets, more than its " + std::to_string(bytes) + " bytes can hold)";
    return Off_reading::Malformed;
  }
  const std::size_t nv = static_cast<std::size_t>(counts[0]), nf = static_cast<std::size_t>(counts[1]);
  take_line(); // the rest of the counts line is ignored, as CGAL does
  points.clear();
  polygons.clear();
  points.reserve(nv);
  polygons.reserve(nf);
  for(std::size_t v = 0; v < nv; ++v)
  {
    skip_to_content();
    if(at == end)
      return fail("the file ends after " + std::to_string(v) + " of its " + std::to_string(nv) + " vertices");
    const auto content = take_line();
    const char* p = content.first;
    double x[4] = {0, 0, 0, 1};
    for(int k = 0; k < (homogeneous ? 4 : 3); ++k)
      if(!number(p, content.second, x[k]))
        return fail("vertex " + std::to_string(v) + " needs " + (homogeneous ? "4" : "3") + " coordinates");
    for(int k = 0; k < 3; ++k)
      x[k] /= x[3];
    if(!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
    {
      message = "vertex " + std::to_string(v) + " (line " + std::to_string(line) + ") has a NaN or infinite coordinate";
      return Off_reading::Non_finite;
    }
    points.push_back(Point(x[0], x[1], x[2]));
  }
  for(std::size_t f = 0; f < nf; ++f)
  {
    skip_to_content();
    if(at == end)
      return fail("the file ends after " + std::to_string(f) + " of its " + std::to_string(nf) + " facets");
    const auto content = take_line();
    const char* p = content.first;
    double n = 0;
    if(!number(p, content.second, n))
      return fail("facet " + std::to_string(f) + " does not start with its number of vertices");
    if(!is_count(n, double(content.second - content.first)))
      return fail("facet " + std::to_string(f) + " announces " + number_text(n) + " vertices");
    polygons.emplace_back();
    auto& polygon = polygons.back();
    polygon.reserve(static_cast<std::size_t>(n));
    for(std::size_t k = 0; k < static_cast<std::size_t>(n); ++k)
    {
      double index = 0;
      if(!number(p, content.second, index))
        return fail("facet " + std::to_string(f) + " has fewer than " + number_text(n) + " vertex indices");
      if(!(is_count(index, double(nv)) && index < double(nv)))
        return fail("facet " + std::to_string(f) + " refers to vertex " + number_text(index) + " of " +
                    std::to_string(nv));
      polygon.push_back(static_cast<std::size_t>(index));
    }
  }
  return Off_reading::Read;
}

namespace ply {

/// Reads one property of one item as CGAL's PLY reader does (its own number readers),
/// without storing it; a list's size is checked before its items are read.
struct Property_walker
{
  virtual ~Property_walker() {}
  /// false when a list announces more items than a file of `bytes` bytes can hold
  virtual bool walk(std::istream& in, std::size_t bytes) = 0;
};

template <class T>
struct Number_walker : Property_walker
{
  explicit Number_walker(std::size_t format) : number("", format) {}
  bool walk(std::istream& in, std::size_t) override
  {
    number.get(in);
    return true;
  }
  CGAL::IO::internal::PLY_read_typed_number<T> number;
};

template <class Size, class Index>
struct List_walker : Property_walker
{
  explicit List_walker(std::size_t format) : size("", format), index("", format), binary(format != 0) {}
  bool walk(std::istream& in, std::size_t bytes) override
  {
    size.get(in);
    if(!in)
      return true; // CGAL's reader fails here too
    // CGAL converts the size the same way before allocating that many indices
    const std::size_t n = static_cast<std::size_t>(size.buffer());
    if(n > bytes / (binary ? sizeof(Index) : 1) + 1)
      return false;
    for(std::size_t i = 0; i < n && in; ++i)
      index.get(in);
    return true;
  }
  CGAL::IO::internal::PLY_read_typed_number<Size> size;
  CGAL::IO::internal::PLY_read_typed_number<Index> index;
  bool binary;
};

/// The number walker for a PLY type name, as CGAL's reader maps names to types; null
/// for a name it does not know (CGAL then ignores the property).
inline Property_walker* number_walker(const std::string& type, std::size_t format)
{
  if(type == "char" || type == "int8") return new Number_walker<boost::int8_t>(format);
  if(type == "uchar" || type == "uint8") return new Number_walker<boost::uint8_t>(format);
  if(type == "short" || type == "int16") return new Number_walker<boost::int16_t>(format);
  if(type == "ushort" || type == "uint16") return new Number_walker<boost::uint16_t>(format);
  if(type == "int" || type == "int32") return new Number_walker<boost::int32_t>(format);
  if(type == "uint" || type == "uint32") return new Number_walker<boost::uint32_t>(format);
  if(type == "float" || type == "float32") return new Number_walker<float>(format);
  if(type == "double" || type == "float64") return new Number_walker<double>(format);
  return nullptr;
}

template <class Size>
Property_walker* list_walker_with_size(const std::string& index, std::size_t format)
{
  if(index == "char" || index == "int8") return new List_walker<Size, boost::int8_t>(format);
  if(index == "uchar" || index == "uint8") return new List_walker<Size, boost::uint8_t>(format);
  if(index == "short" || index == "int16") return new List_walker<Size, boost::int16_t>(format);
  if(index == "ushort" || index == "uint16") return new List_walker<Size, boost::uint16_t>(format);
  if(index == "int" || index == "int32") return new List_walker<Size, boost::int32_t>(format);
  if(index == "uint" || index == "uint32") return new List_walker<Size, boost::uint32_t>(format);
  if(index == "float" || index == "float32") return new List_walker<Size, float>(format);
  if(index == "double" || index == "float64") return new List_walker<Size, double>(format);
  return nullptr;
}

inline Property_walker* list_walker(const std::string& size, const std::string& index, std::size_t format)
{
  if(size == "uchar" || size == "uint8") return list_walker_with_size<boost::uint8_t>(index, format);
  if(size == "char" || size == "int8") return list_walker_with_size<boost::int8_t>(index, format);
  if(size == "ushort" || size == "uint16") return list_walker_with_size<boost::uint16_t>(index, format);
  if(size == "short" || size == "int16") return list_walker_with_size<boost::int16_t>(index, format);
  if(size == "uint" || size == "uint32") return list_walker_with_size<boost::uint32_t>(index, format);
  if(size == "int" || size == "int32") return list_walker_with_size<boost::int32_t>(index, format);
  return nullptr;
}

struct Element
{
  std::string name;
  std::size_t count = 0;
  std::vector<std::unique_ptr<Property_walker>> properties;
};

/// The type CGAL's soup reader takes for granted for property `property` of element
/// `element` (it casts without checking and dereferences the null pointer a mismatch
/// gives), as the alternatives it accepts, or null when any type will do.
inline const char* const* required_types(const std::string& element, const std::string& property)
{
  static const char* const real[] = {"float", "float32", "double", "float64", nullptr};
  static const char* const byte[] = {"uchar", "uint8", nullptr};
  static const char* const unsigned_int[] = {"uint", "uint32", nullptr};
  static const char* const single[] = {"float", "float32", nullptr};
  const bool color = property == "red" || property == "green" || property == "blue" || property == "r" ||
                     property == "g" || property == "b";
  if(element == "vertex" || element == "vertices")
  {
    if(property == "x" || property == "y" || property == "z")
      return real;
    if(color)
      return byte;
  }
  if((element == "face" || element == "faces") && color)
    return byte;
  if(element == "halfedge")
  {
    if(property == "source" || property == "target")
      return unsigned_int;
    if(property == "u" || property == "v")
      return single;
  }
  return nullptr;
}

} // namespace ply

/// Vets a PLY file the way CGAL 5.5's reader will read it (same header rules, same
/// number readers), and returns what would go wrong (a sentence starting "not a valid
/// PLY file" or "truncated or corrupt PLY file"), or an empty string. It refuses
/// what that reader mishandles: a property line before any element line (an
/// out-of-bounds write in CGAL), a coordinate or color of a type it does not expect (a
/// null dereference), an element count larger than the file (a loop or an allocation
/// per announced item), and a list size larger than the file (an allocation of up to
/// 2^32 indices before reading them).
inline std::string check_ply_structure(const std::string& path, std::size_t bytes)
{
  std::ifstream in(path, std::ios::binary);
  std::vector<ply::Element> elements;
  std::size_t format = 0; // CGAL's numbering: 0 ASCII, 1 binary little endian, 2 big endian
  std::string line;
  for(std::size_t number = 1; std::getline(in, line); ++number)
  {
    std::istringstream words(line);
    if(number == 1)
    {
      std::string signature;
      if(!(words >> signature) || signature != "ply")
        return "not a valid PLY file (no 'ply' signature)";
      continue;
    }
    if(number == 2)
    {
      std::string tag, name, version;
      if(!(words >> tag >> name >> version))
        return "not a valid PLY file (no format line)";
      if(name == "ascii") format = 0;
      else if(name == "binary_little_endian") format = 1;
      else if(name == "binary_big_endian") format = 2;
      else return "not a valid PLY file (unknown format '" + name + "')";
      continue;
    }
    std::string keyword;
    if(!(words >> keyword))
      return "not a valid PLY file (empty header line " + std::to_string(number) + ")";
    if(keyword == "end_header")
      break;
    if(keyword == "element")
    {
      std::string name;
      std::size_t count = 0;
      if(!(words >> name >> count))
        return "not a valid PLY file (bad element line " + std::to_string(number) + ")";
      if(count > bytes)
        return "truncated or corrupt PLY file (element '" + name + "' announces " + std::to_string(count) +
               " items, more than its " + std::to_string(bytes) + " bytes can hold)";
      elements.emplace_back();
      elements.back().name = name;
      elements.back().count = count;
    }
    else if(keyword == "property")
    {
      if(elements.empty())
        return "not a valid PLY file (a property before any element, line " + std::to_string(number) + ")";
      std::string type, name;
      if(!(words >> type >> name))
        return "not a valid PLY file (bad property line " + std::to_string(number) + ")";
      ply::Property_walker* walker = nullptr;
      if(type == "list")
      {
        const std::string size_type = name;
        std::string index;
        if(!(words >> index >> name))
          return "not a valid PLY file (bad list property line " + std::to_string(number) + ")";
        walker = ply::list_walker(size_type, index, format);
      }
      else
        walker = ply::number_walker(type, format);
      if(const char* const* allowed = ply::required_types(elements.back().name, name))
      {
        bool fits = false;
        for(; *allowed != nullptr; ++allowed)
          fits = fits || type == *allowed;
        if(!fits)
        {
          delete walker;
          return "not a valid PLY file (line " + std::to_string(number) + ": property '" + name + "' of '" +
                 elements.back().name + "' cannot be of type " + type + ")";
        }
      }
      if(walker)
        elements.back().properties.emplace_back(walker);
    }
  }
  for(ply::Element& element : elements)
    for(std::size_t item = 0; item < element.count && in; ++item)
      for(std::unique_ptr<ply::Property_walker>& property : element.properties)
      {
        if(!property->walk(in, bytes))
          return "truncated or corrupt PLY file (a list announces more items than the file can hold)";
        if(!in)
          return std::string(); // truncated or malformed: CGAL's reader says so itself
      }
  return std::string();
}

} // namespace Cylindrical
} // namespace internal
} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_UNTRUSTED_FILE_H
