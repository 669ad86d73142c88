// The emitter on a small spec and two hand-written kernels: the exact statements of a kernel's
// body (temporaries, a guard that zeroes the outputs, arguments marked unused), its declaration
// (wrapped at 100 columns as clang-format would), and the two files: the header's banner, ABI
// macros, parameter struct, prototypes and tables; the source's tables, default parameters and
// kernel definitions; baked and Cartesian-less variants; the same text on every run.
#include "generator/emitter.h"

#include <fmt/format.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "description/structure_hash.h"
#include "generator/c_printer.h"
#include "generator/optimiser.h"
#include "generator/symbols.h"

using namespace underact;
using namespace underact::gen;

namespace {

// Two links, q1 actuated, q2 passive; numbers exact in binary so that they print short.
const char* const kTinyYaml = R"(name: tiny
gravity: [0.0, -9.75]
joints:
  - name: q1
    actuated: true
    link: {mass: 1.5, inertia: 0.25, length: 0.5, com: 0.25}
  - name: q2
    actuated: false
    link: {mass: 0.75, inertia: 0.125, length: 0.5, com: 0.375}
control:
  controlled: [q2]
  cartesian: [x]
)";

// Four links: no Cartesian law.
const char* const kTiny4Yaml = R"(name: tiny4
joints:
  - {name: a, actuated: true, link: {mass: 1.0, inertia: 0.5, length: 0.5, com: 0.25}}
  - {name: b, actuated: false, link: {mass: 1.0, inertia: 0.5, length: 0.5, com: 0.25}}
  - {name: c, actuated: true, link: {mass: 1.0, inertia: 0.5, length: 0.5, com: 0.25}}
  - {name: d, actuated: false, link: {mass: 1.0, inertia: 0.5, length: 0.5, com: 0.25}}
)";

description::RobotSpec tiny(const char* yaml = kTinyYaml) {
  return description::parse_robot_spec(yaml, "/some/folder/tiny.yaml");
}

/// out = (2 q1, t0) with t0 = sin(q1) m1: reads p and q.
Kernel scaled_sine(const ModelSymbols& s) {
  Kernel k;
  k.name = "scaled_sine";
  k.summary = "A test kernel, eq. (0)";
  k.inputs = {{"q", s.q}};
  const symbol t0("t0");
  k.body.push_back({Statement::Kind::assign, t0, GiNaC::sin(s.q[0]) * s.params.mass[0], {}});
  k.outputs = {{"out", {2 * s.q[0], t0}}};
  return k;
}

/// out = 1 / q2 guarded by |q2| > 1/2: reads neither p nor qd.
Kernel inverse(const ModelSymbols& s) {
  Kernel k;
  k.name = "inverse";
  k.summary = "Another";
  k.inputs = {{"q", s.q}, {"qd", s.qd}};
  k.body.push_back({Statement::Kind::guard, symbol(), s.q[1], GiNaC::numeric(1, 2)});
  k.outputs = {{"out", {1 / s.q[1]}}};
  k.returns_status = true;
  return k;
}

/// out = sum of sin and cos of `angles` of the sums q1 + q2 (t0) and the joints: angles
/// q1, t0, q2, and (four or more) 2 q1.
Kernel trigonometric(const ModelSymbols& s, int angles) {
  Kernel k;
  k.name = "trigonometric";
  k.summary = "Angles";
  k.inputs = {{"q", s.q}};
  const symbol t0("t0");
  k.body.push_back({Statement::Kind::assign, t0, s.q[0] + s.q[1], {}});
  const std::vector<ex> angle{s.q[0], t0, s.q[1], 2 * s.q[0]};
  ex sum = 0;
  for (int j = 0; j < angles; ++j) {
    const symbol c(fmt::format("t{}", 2 * j + 1)), si(fmt::format("t{}", 2 * j + 2));
    k.body.push_back({Statement::Kind::assign, c, GiNaC::cos(angle[j]), {}});
    k.body.push_back({Statement::Kind::assign, si, GiNaC::sin(angle[j]), {}});
    sum += c + si;
  }
  k.outputs = {{"out", {sum}}};
  return k;
}

bool contains(const std::string& text, const std::string& piece) {
  return text.find(piece) != std::string::npos;
}

}  // namespace

namespace {

/// A kernel's body as emit() prints it.
std::vector<std::string> body_of(const Kernel& k, const ModelSymbols& s) {
  return kernel_body("tiny", k, s, statement_values(k, s), trig_block(k, s));
}

/// emit() with each kernel's operation counts, as generate() gives them.
std::vector<GeneratedFile> emit_all(const description::RobotSpec& spec, const ModelSymbols& s,
                                    const std::vector<Kernel>& kernels) {
  std::vector<OpCount> ops;
  for (const Kernel& k : kernels) ops.push_back(count_ops(k));
  return emit(spec, s, kernels, ops);
}

}  // namespace

TEST_CASE("a kernel's body: temporaries, outputs, unused arguments marked",
          "[generator][emitter]") {
  const ModelSymbols s = make_symbols(tiny(), false);
  const CPrinter printer(s.c_names);
  const Kernel k = scaled_sine(s);
  CHECK(body_of(k, s) ==
        std::vector<std::string>{"const double t0 = " + printer.print(k.body[0].value) + ";",
                                 "out[0] = 2.0 * q[0];", "out[1] = t0;"});
  CHECK(printer.print(k.body[0].value).find("p->mass[0]") != std::string::npos);
}

TEST_CASE("a guard zeroes every output and returns 1, a status kernel returns 0",
          "[generator][emitter]") {
  const ModelSymbols s = make_symbols(tiny(), false);
  CHECK(body_of(inverse(s), s) == std::vector<std::string>{"(void)p;", "(void)qd;",
                                                           "if (!(fabs(q[1]) > 0.5)) {",
                                                           "  out[0] = 0.0;", "  return 1;", "}",
                                                           "out[0] = 1.0 / q[1];", "return 0;"});
}

TEST_CASE("four or more angles: every sin and cos in one call, the sums they read first",
          "[generator][emitter]") {
  const ModelSymbols s = make_symbols(tiny(), false);
  const std::vector<std::string> body = body_of(trigonometric(s, 4), s);
  const std::vector<std::string> head{"(void)p;",
                                      "const double t0 = q[0] + q[1];",
                                      "double angle[4], sine[4], cosine[4];",
                                      "angle[0] = q[0];",
                                      "angle[1] = t0;",
                                      "angle[2] = q[1];",
                                      "angle[3] = 2.0 * q[0];",
                                      "tiny_sincos4(angle, sine, cosine);",
                                      "const double t1 = cosine[0];",
                                      "const double t2 = sine[0];",
                                      "const double t3 = cosine[1];"};
  REQUIRE(body.size() > head.size());
  CHECK(std::vector<std::string>(body.begin(), body.begin() + head.size()) == head);
  CHECK(body[head.size() + 4] == "const double t8 = sine[3];");
  CHECK(std::count(body.begin(), body.end(), "const double t0 = q[0] + q[1];") == 1);
  // Fewer angles: sin and cos inline, as before (GCC pairs them into sincos).
  const std::vector<std::string> three = body_of(trigonometric(s, 3), s);
  CHECK(three[1] == "const double t0 = q[0] + q[1];");
  CHECK(three[2] == "const double t1 = cos(q[0]);");
  CHECK(std::none_of(three.begin(), three.end(),
                     [](const std::string& l) { return contains(l, "sincos"); }));
  // The file defines the helper once, only where a kernel calls it.
  const description::RobotSpec spec = tiny();
  const std::string with = emit_all(spec, s, {trigonometric(s, 4), trigonometric(s, 4)})[1].text;
  CHECK(contains(with,
                 "static UNDERACT_SINCOS void tiny_sincos4(const double* UNDERACT_RESTRICT x,"));
  CHECK(with.find("void tiny_sincos4(") == with.rfind("void tiny_sincos4("));
  const std::string without = emit_all(spec, s, {trigonometric(s, 3)})[1].text;
  CHECK(!contains(without, "sincos"));
}

TEST_CASE("declarations: one line when it fits, else wrapped at 100 aligned after '('",
          "[generator][emitter]") {
  const ModelSymbols s = make_symbols(tiny(), false);
  CHECK(kernel_declaration("tiny", inverse(s), ";") ==
        "int tiny_inverse(const tiny_params* p, const double* q, const double* qd, double* out);");
  CHECK(kernel_declaration("tiny", scaled_sine(s), " {") ==
        "void tiny_scaled_sine(const tiny_params* p, const double* q, double* out) {");
  Kernel wide = scaled_sine(s);
  wide.name = "a_kernel_with_a_long_name";
  for (const char* in : {"first_input_array", "second_input_array", "third_input_array"})
    wide.inputs.push_back({in, s.q});
  const std::string text = kernel_declaration("tiny", wide, " UNDERACT_NOEXCEPT;");
  const std::string head = "void tiny_a_kernel_with_a_long_name(";
  REQUIRE(text.rfind(head, 0) == 0);
  std::istringstream lines(text);
  std::string line, joined;
  int count = 0;
  while (std::getline(lines, line)) {
    CHECK(line.size() <= 100);
    if (count++ > 0) {  // a continuation: aligned after the '('
      CHECK(line.rfind(std::string(head.size(), ' '), 0) == 0);
      CHECK(line[head.size()] != ' ');
      line = " " + line.substr(head.size());
    }
    joined += line;
  }
  CHECK(count > 1);
  CHECK(joined ==
        head +
            "const tiny_params* p, const double* q, const double* first_input_array, "
            "const double* second_input_array, const double* third_input_array, double* out) "
            "UNDERACT_NOEXCEPT;");
}

TEST_CASE("the header: banner, guard, ABI macros, parameter struct, prototypes, tables",
          "[generator][emitter]") {
  const description::RobotSpec spec = tiny();
  const ModelSymbols s = make_symbols(spec, false);
  const std::vector<GeneratedFile> files = emit_all(spec, s, {scaled_sine(s), inverse(s)});
  REQUIRE(files.size() == 3);
  CHECK(files[0].name == "tiny.h");
  // The kernel table: the runtime's header copied in, the spec's structure hash, the ABI.
  CHECK(files[2].name == "tiny_table.c");
  CHECK(files[2].text.find("#define UNDERACT_KERNEL_ABI ") != std::string::npos);
  CHECK(files[2].text.find('"' + description::structure_hash(spec) + '"') != std::string::npos);
  const std::string& h = files[0].text;
  CHECK(h.rfind(std::string("/** @file\n * tiny.h: generated by underact-gen ") +
                    kGeneratorVersion + " from tiny.yaml. Do not edit.\n",
                0) == 0);
  for (const char* piece :
       {"#ifndef UNDERACT_GENERATED_TINY_H\n#define UNDERACT_GENERATED_TINY_H\n",
        "#define UNDERACT_NOEXCEPT noexcept\n", "extern \"C\" {\n",
        "#define tiny_DOF 2\n#define tiny_ACTUATED 1\n#define tiny_PASSIVE 1\n"
        "#define tiny_HAS_CARTESIAN 1\n"
        "#define tiny_BAKED 0\n",
        "typedef struct tiny_params {\n"
        "  double mass[2], inertia[2], length[2], com[2], gravity[2];\n"
        "} tiny_params;\n",
        "/** The spec's values. */\nvoid tiny_default_params(tiny_params* p) UNDERACT_NOEXCEPT;\n",
        "extern const int tiny_controlled[1];\n", "extern const int tiny_actuated_joints[1];\n",
        "extern const int tiny_passive_joints[1];\n", "extern const int tiny_cartesian[1];\n",
        "#endif /* UNDERACT_GENERATED_TINY_H */\n"})
    CHECK(contains(h, piece));
  // Each kernel's prototype under its summary (a Doxygen comment).
  for (const Kernel& k : {scaled_sine(s), inverse(s)})
    CHECK(contains(h, "/** " + k.summary + ". */\n" +
                          kernel_declaration("tiny", k, " UNDERACT_NOEXCEPT;") + "\n"));
}

TEST_CASE("the source: tables, default parameters, kernel definitions", "[generator][emitter]") {
  const description::RobotSpec spec = tiny();
  const ModelSymbols s = make_symbols(spec, false);
  const std::vector<Kernel> kernels{scaled_sine(s), inverse(s)};
  const std::vector<GeneratedFile> files = emit_all(spec, s, kernels);
  CHECK(files[1].name == "tiny.c");
  const std::string& c = files[1].text;
  CHECK(c.rfind("/* tiny.c: generated by underact-gen ", 0) == 0);
  CHECK(!contains(c, "baked in"));
  for (const char* piece :
       {"#include \"tiny.h\"\n\n#include <math.h>\n", "const int tiny_controlled[1] = {1};\n",
        "const int tiny_actuated_joints[1] = {0};\n", "const int tiny_cartesian[1] = {0};\n",
        "void tiny_default_params(tiny_params* p) UNDERACT_NOEXCEPT {\n"
        "  p->mass[0] = 1.5;\n  p->mass[1] = 0.75;\n"
        "  p->inertia[0] = 0.25;\n  p->inertia[1] = 0.125;\n"
        "  p->length[0] = 0.5;\n  p->length[1] = 0.5;\n"
        "  p->com[0] = 0.25;\n  p->com[1] = 0.375;\n"
        "  p->gravity[0] = 0.0;\n  p->gravity[1] = -9.75;\n}\n"})
    CHECK(contains(c, piece));
  for (const Kernel& k : kernels) {
    INFO(k.name);
    std::string definition = kernel_declaration("tiny", k, " UNDERACT_NOEXCEPT {") + "\n";
    for (const std::string& line : body_of(k, s)) definition += "  " + line + "\n";
    CHECK(contains(c, " */\n" + definition + "}\n"));
    CHECK(contains(c, "\n/* " + k.summary + ".\n"));  // the comment above it, then its op counts
  }
}

TEST_CASE("baked parameters and a robot without a Cartesian law change the text accordingly",
          "[generator][emitter]") {
  const description::RobotSpec spec = tiny();
  const ModelSymbols baked = make_symbols(spec, true);
  const std::vector<GeneratedFile> b = emit_all(spec, baked, {scaled_sine(baked)});
  CHECK(contains(b[0].text, "#define tiny_BAKED 1\n"));
  CHECK(contains(b[1].text, "The spec's parameter\n * values are baked in as constants"));
  CHECK(contains(b[1].text, "  (void)p;\n"));  // m1 is a number now: p is not read

  const description::RobotSpec four = tiny(kTiny4Yaml);
  REQUIRE(!four.has_cartesian());
  const ModelSymbols s4 = make_symbols(four, false);
  const std::vector<GeneratedFile> f = emit_all(four, s4, {scaled_sine(s4)});
  CHECK(contains(f[0].text,
                 "#define tiny4_DOF 4\n#define tiny4_ACTUATED 2\n#define tiny4_PASSIVE 2\n"
                 "#define tiny4_HAS_CARTESIAN 0\n"));
  CHECK(!contains(f[0].text, "tiny4_cartesian"));
  CHECK(!contains(f[1].text, "tiny4_cartesian"));
  CHECK(contains(f[1].text, "const int tiny4_actuated_joints[2] = {0, 2};\n"));
}

TEST_CASE("the emitted text is the same on every run", "[generator][emitter]") {
  const description::RobotSpec spec = tiny();
  const ModelSymbols s = make_symbols(spec, false);
  const std::vector<GeneratedFile> a = emit_all(spec, s, {scaled_sine(s), inverse(s)});
  const ModelSymbols s2 = make_symbols(spec, false);  // fresh symbols: same names, same text
  const std::vector<GeneratedFile> b = emit_all(spec, s2, {scaled_sine(s2), inverse(s2)});
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    CHECK(a[i].name == b[i].name);
    CHECK(a[i].text == b[i].text);
  }
}

TEST_CASE("a long summary wraps at 100 columns in both files, its words kept in order",
          "[generator][emitter]") {
  const description::RobotSpec spec = tiny();
  const ModelSymbols s = make_symbols(spec, false);
  Kernel k = scaled_sine(s);
  k.summary.clear();
  for (int w = 0; w < 40; ++w) k.summary += (w ? " word" : "Word") + std::to_string(w);
  for (const GeneratedFile& f : emit_all(spec, s, {k})) {
    INFO(f.name);
    if (f.name == "tiny_table.c") continue;  // no kernel comments there
    std::istringstream lines(f.text);
    std::string line, comment;
    bool inside = false;
    while (std::getline(lines, line)) {
      CHECK(line.size() <= 100);
      const bool doxygen = line.rfind("/** Word0 ", 0) == 0;  // the header's
      if (doxygen || line.rfind("/* Word0 ", 0) == 0) inside = true;
      if (!inside) continue;
      comment += line.substr(doxygen ? 4 : 3);  // after "/** ", "/* " or " * "
      if (line.find(k.summary.substr(k.summary.size() - 6)) != std::string::npos) break;
      comment += " ";
    }
    CHECK(comment.rfind(k.summary + ".", 0) == 0);
  }
}
