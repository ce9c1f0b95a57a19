// Legacy VTK reader for the DEM's own snapshots (see vtk_reader.hpp).
#include "dem/vtk_reader.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace vibcon::dem {

namespace {

class VtkTokens {
 public:
  VtkTokens(const std::filesystem::path& path) : path_(path), in_(path) {
    if (!in_) fail("cannot be read");
  }
  bool next(std::string& word) { return static_cast<bool>(in_ >> word); }
  std::string word(const char* what) {
    std::string w;
    if (!(in_ >> w)) fail(std::string("ends before ") + what);
    return w;
  }
  double number(const char* what) {
    double v;
    if (!(in_ >> v)) fail(std::string("ends or has a non-number in ") + what);
    return v;
  }
  std::size_t count(const char* what) {
    long long v;
    if (!(in_ >> v) || v < 0) fail(std::string("has no valid count for ") + what);
    return static_cast<std::size_t>(v);
  }
  void skip_line() {
    std::string rest;
    std::getline(in_, rest);
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw std::runtime_error("VTK file " + path_.string() + " " + why);
  }

 private:
  std::filesystem::path path_;
  std::ifstream in_;
};

void skip_numbers(VtkTokens& t, std::size_t n, const char* what) {
  for (std::size_t k = 0; k < n; ++k) t.number(what);
}

}  // namespace

VtkPoints read_vtk_points(const std::filesystem::path& path) {
  VtkTokens t(path);
  std::string word;
  if (!t.next(word) || word != "#" || t.word("the header") != "vtk") t.fail("is not a VTK legacy file");
  t.skip_line();  // version
  t.skip_line();  // title
  if (t.word("the format") != "ASCII") t.fail("is not ASCII");
  VtkPoints v;
  std::size_t n = 0;
  bool has_points = false;
  while (t.next(word)) {
    if (word == "DATASET") {
      t.word("the dataset type");
    } else if (word == "POINTS") {
      n = t.count("POINTS");
      has_points = true;
      t.word("the point type");
      v.points.resize(n);
      for (auto& p : v.points)
        for (double& c : p) c = t.number("POINTS");
    } else if (word == "VERTICES" || word == "LINES" || word == "POLYGONS") {
      t.count(word.c_str());
      skip_numbers(t, t.count(word.c_str()), word.c_str());
    } else if (word == "POINT_DATA" || word == "CELL_DATA") {
      if (word == "CELL_DATA") break;  // cell data (contact forces) is not point data
      if (t.count("POINT_DATA") != n) t.fail("has POINT_DATA for another number of points than POINTS");
    } else if (word == "SCALARS") {
      const std::string name = t.word("a scalar's name");
      t.skip_line();  // type and components
      if (t.word("LOOKUP_TABLE") != "LOOKUP_TABLE") t.fail("has SCALARS " + name + " without LOOKUP_TABLE");
      t.word("the lookup table");
      auto& values = v.scalars[name];
      values.resize(n);
      for (double& x : values) x = t.number(name.c_str());
    } else if (word == "VECTORS") {
      const std::string name = t.word("a vector's name");
      t.word("the vector type");
      auto& values = v.vectors[name];
      values.resize(n);
      for (auto& p : values)
        for (double& c : p) c = t.number(name.c_str());
    } else {
      t.fail("has an unknown section " + word);
    }
  }
  if (!has_points) t.fail("holds no POINTS");
  return v;
}

}  // namespace vibcon::dem
