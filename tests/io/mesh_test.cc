#include "core/io/mesh.h"

#include <catch2/catch.hpp>
#include <cstdint>
#include <cstring>

#include "core/util/errors.h"
#include "core/util/fs.h"
#include "tests/support/temp_dir.h"

namespace ppc {
namespace {

using Catch::Matchers::Contains;

// A tetrahedron with distinct vertex colours.
Mesh Tetrahedron() {
  Mesh m;
  m.vertices.resize(3, 4);
  m.vertices << 0, 100, 0, 0,  //
      0, 0, 50, 0,             //
      0, 0, 0, 25;
  m.faces.resize(3, 4);
  m.faces << 0, 0, 0, 1,  //
      2, 1, 3, 2,         //
      1, 3, 2, 3;
  m.colors.resize(3, 4);
  m.colors << 1, 0, 0, 1,  //
      0, 1, 0, 1,          //
      0, 0, 1, 1;
  m.ComputeNormals();
  return m;
}

TEST_CASE("Mesh.WritePlyLoadBinary", "[io]") {
  testing::TempDir dir;
  const Mesh m = Tetrahedron();
  WritePly(m, dir.File("obj_000001.ply"));
  const Mesh back = LoadMesh(dir.File("obj_000001.ply"));
  REQUIRE(back.NumVertices() == 4);
  REQUIRE(back.NumFaces() == 4);
  CHECK(back.vertices == m.vertices);  // float32 binary: exact
  CHECK(back.faces == m.faces);
  CHECK((back.colors - m.colors).cwiseAbs().maxCoeff() < 1.0f / 255);
  CHECK((back.normals - m.normals).cwiseAbs().maxCoeff() < 1e-6f);
  CHECK(back.ComputeDiameter() == Approx(std::sqrt(100.0 * 100 + 50 * 50)).epsilon(1e-6));
  const Mesh scaled = LoadMesh(dir.File("obj_000001.ply"), 10.0f);
  CHECK(scaled.vertices(0, 1) == Approx(1000.0f));
}

// assimp skips whitespace bytes after end_header even in binary PLY: a first vertex whose x begins
// with 0x0a used to shift every record ("mIndices[0] is out of range"); WritePly reorders it.
TEST_CASE("Mesh.WritePlyFirstByteWhitespace", "[io]") {
  testing::TempDir dir;
  Mesh m = Tetrahedron();
  for (const uint32_t low : {0x09U, 0x0aU, 0x0bU, 0x0cU, 0x0dU, 0x20U}) {  // ~10 + ulps: first byte \t \n \v \f \r ' '
    const uint32_t bits = 0x41200000U | low;
    float x = 0;
    std::memcpy(&x, &bits, 4);
    m.vertices(0, 0) = x;
    m.ComputeNormals();
    WritePly(m, dir.File("ws.ply"));
    const std::string bytes = ReadFile(dir.File("ws.ply"));
    const size_t data = bytes.find("end_header\n") + 11;
    const auto first = static_cast<unsigned char>(bytes.at(data));
    CHECK(first != 0x0a);
    CHECK(first != 0x0d);
    const Mesh back = LoadMesh(dir.File("ws.ply"));
    REQUIRE(back.NumVertices() == 4);
    REQUIRE(back.NumFaces() == 4);
    // Same triangles in space and same colours, whatever the vertex order.
    for (int f = 0; f < 4; ++f)
      for (int c = 0; c < 3; ++c) {
        CHECK(back.vertices.col(back.faces(c, f)) == m.vertices.col(m.faces(c, f)));
        CHECK((back.colors.col(back.faces(c, f)) - m.colors.col(m.faces(c, f))).cwiseAbs().maxCoeff() < 1.0f / 255);
      }
  }
}

TEST_CASE("Mesh.AsciiPlyWithColoursAndNormals", "[io]") {
  testing::TempDir dir;
  WriteFileAtomic(dir.File("a.ply"),
                  "ply\nformat ascii 1.0\nelement vertex 3\n"
                  "property float x\nproperty float y\nproperty float z\n"
                  "property float nx\nproperty float ny\nproperty float nz\n"
                  "property uchar red\nproperty uchar green\nproperty uchar blue\n"
                  "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
                  "0 0 0 0 0 1 255 0 0\n10 0 0 0 0 1 0 255 0\n0 20 0 0 0 1 0 0 255\n3 0 1 2\n");
  const Mesh m = LoadMesh(dir.File("a.ply"));
  REQUIRE(m.NumVertices() == 3);
  REQUIRE(m.NumFaces() == 1);
  CHECK(m.vertices.col(2) == Eigen::Vector3f(0, 20, 0));
  CHECK(m.colors.col(0).isApprox(Eigen::Vector3f(1, 0, 0)));
  CHECK(m.colors.col(2).isApprox(Eigen::Vector3f(0, 0, 1)));
  CHECK(m.normals.col(1).isApprox(Eigen::Vector3f(0, 0, 1)));
}

TEST_CASE("Mesh.Obj", "[io]") {
  testing::TempDir dir;
  WriteFileAtomic(dir.File("q.obj"), "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
  const Mesh m = LoadMesh(dir.File("q.obj"));
  CHECK(m.NumFaces() == 2);  // the quad is triangulated
  CHECK(m.vertices.colwise().maxCoeff().maxCoeff() == 1.0f);
  CHECK(m.colors.col(0).isApprox(Eigen::Vector3f::Constant(0.5f)));  // no colours: mid grey
  CHECK(std::abs(m.normals.col(0).z()) == Approx(1.0f));             // computed from the face
}

TEST_CASE("Mesh.TruncatedPlyFails", "[io]") {
  testing::TempDir dir;
  WritePly(Tetrahedron(), dir.File("full.ply"));
  const std::string bytes = ReadFile(dir.File("full.ply"));
  WriteFileAtomic(dir.File("cut.ply"), bytes.substr(0, bytes.size() - 30));
  REQUIRE_THROWS_AS(LoadMesh(dir.File("cut.ply")), IoError);
  REQUIRE_THROWS_WITH(LoadMesh(dir.File("cut.ply")), Contains("cut.ply"));
  const size_t body = bytes.find("end_header\n") + 11;
  WriteFileAtomic(dir.File("body.ply"), bytes.substr(0, body + 20));  // inside the vertex block
  REQUIRE_THROWS_WITH(LoadMesh(dir.File("body.ply")), Contains("body.ply") && Contains("truncated PLY"));
  WriteFileAtomic(dir.File("header.ply"), bytes.substr(0, 100));
  REQUIRE_THROWS_WITH(LoadMesh(dir.File("header.ply")), Contains("header.ply") && Contains("truncated PLY header"));
  REQUIRE_THROWS_WITH(LoadMesh(dir.File("none.ply")), Contains("does not exist"));
}

// Inputs from fuzz/ply_mesh on which assimp aborted the process, read out of bounds or leaked: each
// is refused with an IoError naming the file before assimp sees it.
TEST_CASE("Mesh.MalformedPlyRefusedBeforeAssimp", "[io]") {
  testing::TempDir dir;
  const std::string ascii_header =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n";
  // The full file (header, vertices, one face) with `count` bytes at `what` replaced by `with`.
  const auto edited = [&ascii_header](const std::string& what, size_t count, const std::string& with) {
    std::string text = ascii_header + "3 0 1 2\n";
    text.replace(text.find(what), count, with);
    return text;
  };
  WriteFileAtomic(dir.File("no_faces.ply"), ascii_header);  // assimp's triangulation asserted
  // The face element is missing altogether: the size pre-check (one byte per scalar at least) sees it.
  REQUIRE_THROWS_WITH(LoadMesh(dir.File("no_faces.ply")), Contains("no_faces.ply") && Contains("truncated PLY"));
  WriteFileAtomic(dir.File("empty_face.ply"), ascii_header + "0\n");
  REQUIRE_THROWS_WITH(LoadMesh(dir.File("empty_face.ply")), Contains("face 0 has no vertex indices"));
  WriteFileAtomic(dir.File("ok.ply"), ascii_header + "3 0 1 2\n");
  CHECK(LoadMesh(dir.File("ok.ply")).NumFaces() == 1);
  // assimp reserved a list's length before reading it: 12 GB for this 150-byte file.
  WriteFileAtomic(dir.File("huge_list.ply"), ascii_header + "3000000000 0 1 2\n");
  REQUIRE_THROWS_WITH(LoadMesh(dir.File("huge_list.ply")),
                      Contains("huge_list.ply") && Contains("list length '3000000000'") && Contains("type uchar"));
  WriteFileAtomic(dir.File("long_list.ply"), ascii_header + "200 0 1 2\n");  // a uchar count, 3 values
  REQUIRE_THROWS_WITH(LoadMesh(dir.File("long_list.ply")), Contains("truncated PLY") && Contains("a list of 200"));
  WriteFileAtomic(dir.File("word_list.ply"), ascii_header + "three 0 1 2\n");
  REQUIRE_THROWS_WITH(LoadMesh(dir.File("word_list.ply")), Contains("body line 4") && Contains("list length 'three'"));
  // "0/0" was two values to assimp and one word here: the next line's number became a list length.
  std::string slash = edited("1 0 0\n", 6, "1 0 0/0 1 0\n");
  WriteFileAtomic(dir.File("slash.ply"), slash);
  REQUIRE_THROWS_WITH(LoadMesh(dir.File("slash.ply")),
                      Contains("body line 2") && Contains("'0/0' is not a value of type float"));
  WriteFileAtomic(dir.File("more.ply"), ascii_header + "3 0 1 2 0\n");
  REQUIRE_THROWS_WITH(LoadMesh(dir.File("more.ply")), Contains("more values than the header declares"));
  WriteFileAtomic(dir.File("blank_line.ply"), ascii_header + "\n3 0 1 2\n");  // assimp reads a face there
  REQUIRE_THROWS_WITH(LoadMesh(dir.File("blank_line.ply")), Contains("body line 4") && Contains("fewer values"));
  // A property line with more words, bytes above 127 in the name: assimp misread it (3.5 GB).
  std::string garbled = edited("property float x", 16, "property float \x88\xf5operty float x");
  WriteFileAtomic(dir.File("garbled.ply"), garbled);
  REQUIRE_THROWS_WITH(LoadMesh(dir.File("garbled.ply")),
                      Contains("header line 4") && Contains("byte 0x88 at column 16"));
  garbled.replace(garbled.find("\x88\xf5"), 2, "x ");  // printable, but more words
  WriteFileAtomic(dir.File("garbled.ply"), garbled);
  REQUIRE_THROWS_WITH(LoadMesh(dir.File("garbled.ply")),
                      Contains("header line 4") && Contains("property list COUNT TYPE NAME"));
  // Element lines with control bytes and more words: assimp corrupted its heap.
  std::string element = edited("element vertex 3", 16, std::string("element ver\x01x\0\0 3 int", 22));
  WriteFileAtomic(dir.File("element.ply"), element);
  REQUIRE_THROWS_WITH(LoadMesh(dir.File("element.ply")), Contains("header line 3") && Contains("byte 0x01"));
  // An element name of leading digits: assimp took it for a count (64 GB; fuzz/ply_mesh).
  element = edited("element face 1", 14, "element 777777777777777777face 1");
  WriteFileAtomic(dir.File("element.ply"), element);
  REQUIRE_THROWS_WITH(LoadMesh(dir.File("element.ply")), Contains("header line 7") && Contains("starts with a letter"));
  element = edited("element vertex 3", 16, "element vertex 3 int");
  WriteFileAtomic(dir.File("element.ply"), element);
  REQUIRE_THROWS_WITH(LoadMesh(dir.File("element.ply")), Contains("header line 3") && Contains("element NAME COUNT"));
  std::string format = edited("ascii 1.0", 9, "ascii \x01d#.0");
  WriteFileAtomic(dir.File("format.ply"), format);
  REQUIRE_THROWS_WITH(LoadMesh(dir.File("format.ply")), Contains("header line 2") && Contains("byte 0x1d"));
  format = edited("ascii 1.0", 9, "ascii 2.0");
  WriteFileAtomic(dir.File("format.ply"), format);
  REQUIRE_THROWS_WITH(LoadMesh(dir.File("format.ply")), Contains("header line 2") && Contains("format TYPE 1.0"));
  // A binary PLY with an element assimp does not know: it did not step over its data (11 GB).
  const std::string binary_header =
      "ply\nformat binary_big_endian 1.0\nelement vetrtex 3\nproperty float x\nelement face 5\n"
      "property list uint int v\nend_header\n";
  WriteFileAtomic(dir.File("unknown_element.ply"), binary_header + "U" + std::string(31, '\0'));
  REQUIRE_THROWS_WITH(LoadMesh(dir.File("unknown_element.ply")),
                      Contains("header line 3") && Contains("element 'vetrtex'") && Contains("binary PLY"));
  std::string two_formats = edited("element face", 0, "format ascii 1.0\n");  // assimp freed what it had not allocated
  WriteFileAtomic(dir.File("two_formats.ply"), two_formats);
  REQUIRE_THROWS_WITH(LoadMesh(dir.File("two_formats.ply")),
                      Contains("header line 7") && Contains("second format line"));
  // Values that do not fit their declared type: assimp allocated 32 GB for the vertex line whose
  // float x was an 85-digit integer, and 33 GB for a 25-digit one (found by fuzz/ply_mesh: its
  // parser stops inside an integer part beyond 2^64); a uchar count of 300; an int index 1.5; a
  // non-finite float.
  std::string big = edited("1 0 0\n", 1, "0" + std::string(84, '9'));
  WriteFileAtomic(dir.File("big_float.ply"), big);
  REQUIRE_THROWS_WITH(LoadMesh(dir.File("big_float.ply")),
                      Contains("body line 2") && Contains("is not a value of type float"));
  // A carriage return inside a line ended the line for assimp, not here (8 GB; fuzz/ply_mesh); CRLF
  // line ends and UTF-8 in comments are fine.
  std::string cr = edited("1 0 0\n", 6, "1 0\r0\n");
  WriteFileAtomic(dir.File("cr.ply"), cr);
  REQUIRE_THROWS_WITH(LoadMesh(dir.File("cr.ply")), Contains("body line 2") && Contains("byte 0x0d at column 4"));
  std::string crlf = ascii_header + "3 0 1 2\n";
  for (size_t at = crlf.find('\n'); at != std::string::npos; at = crlf.find('\n', at + 2)) crlf.insert(at, "\r");
  crlf.insert(crlf.find("element vertex"), "comment caf\xc3\xa9 \xe2\x82\xac\r\n");
  WriteFileAtomic(dir.File("crlf.ply"), crlf);
  CHECK(LoadMesh(dir.File("crlf.ply")).NumFaces() == 1);
  std::string vt = edited("element face 1", 14, "element face\v1");
  WriteFileAtomic(dir.File("vt.ply"), vt);
  REQUIRE_THROWS_WITH(LoadMesh(dir.File("vt.ply")), Contains("header line 7") && Contains("byte 0x0b"));
  std::string digits = edited("1 0 0\n", 1, "0" + std::string(24, '9'));
  WriteFileAtomic(dir.File("digits.ply"), digits);
  REQUIRE_THROWS_WITH(LoadMesh(dir.File("digits.ply")), Contains("body line 2") && Contains("type float"));
  WriteFileAtomic(dir.File("exponent.ply"),
                  ascii_header.substr(0, ascii_header.size() - 6) + "1e-00001 0 0\n3 0 1 2\n");
  REQUIRE_THROWS_WITH(LoadMesh(dir.File("exponent.ply")), Contains("'1e-00001' is not a value of type float"));
  WriteFileAtomic(dir.File("float_range.ply"), ascii_header.substr(0, ascii_header.size() - 6) + "4e38 0 0\n3 0 1 2\n");
  REQUIRE_THROWS_WITH(LoadMesh(dir.File("float_range.ply")), Contains("'4e38' is not a value of type float"));
  WriteFileAtomic(dir.File("inf.ply"), ascii_header.substr(0, ascii_header.size() - 6) + "inf 0 0\n3 0 1 2\n");
  REQUIRE_THROWS_WITH(LoadMesh(dir.File("inf.ply")), Contains("'inf' is not a value of type float"));
  WriteFileAtomic(dir.File("uchar_count.ply"), ascii_header + "300 0 1 2\n");
  REQUIRE_THROWS_WITH(LoadMesh(dir.File("uchar_count.ply")), Contains("list length '300'") && Contains("type uchar"));
  WriteFileAtomic(dir.File("int_index.ply"), ascii_header + "3 0 1.5 2\n");
  REQUIRE_THROWS_WITH(LoadMesh(dir.File("int_index.ply")), Contains("'1.5' is not a value of type int"));
  WriteFileAtomic(dir.File("in_range.ply"),
                  ascii_header.substr(0, ascii_header.size() - 6) + "-3.4e38 123456789012345678 1e-45\n3 0 1 2\n");
  CHECK(LoadMesh(dir.File("in_range.ply")).NumFaces() == 1);
  std::string extra = edited("vertex_indices", 14, "vertex_indices more");
  WriteFileAtomic(dir.File("extra.ply"), extra);
  REQUIRE_THROWS_WITH(LoadMesh(dir.File("extra.ply")), Contains("header line 8") && Contains("property list COUNT"));

  WritePly(Tetrahedron(), dir.File("full.ply"));
  const std::string bytes = ReadFile(dir.File("full.ply"));
  std::string bad_type = bytes;
  bad_type.replace(bad_type.find("uchar blue"), 5, "uchax");  // assimp read out of bounds
  WriteFileAtomic(dir.File("bad_type.ply"), bad_type);
  REQUIRE_THROWS_WITH(LoadMesh(dir.File("bad_type.ply")),
                      Contains("bad_type.ply") && Contains("header line 12") && Contains("unknown property type"));
  std::string bad_word = bytes;
  bad_word.replace(bad_word.find("property float y"), 8, "propxrty");
  WriteFileAtomic(dir.File("bad_word.ply"), bad_word);
  REQUIRE_THROWS_WITH(LoadMesh(dir.File("bad_word.ply")), Contains("header line 5") && Contains("unknown keyword"));
  // assimp looped forever on a .ply whose magic is not exactly "ply" and that has no end_header.
  WriteFileAtomic(dir.File("magic.ply"), "plY\nformat ascii 1.0\nelement vertex 3\n");
  REQUIRE_THROWS_WITH(LoadMesh(dir.File("magic.ply")), Contains("magic.ply") && Contains("not a PLY file"));
  // The last face's list claims 200 indices: the body ends 800 bytes early.
  std::string long_list = bytes;
  long_list[long_list.size() - 13] = static_cast<char>(200);
  WriteFileAtomic(dir.File("long_list.ply"), long_list);
  REQUIRE_THROWS_WITH(LoadMesh(dir.File("long_list.ply")),
                      Contains("long_list.ply") && Contains("truncated PLY") && Contains("element 1"));
}

}  // namespace
}  // namespace ppc
