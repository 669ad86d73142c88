#include "generator/emitter.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <functional>
#include <kainjow/mustache.hpp>
#include <map>
#include <set>

#include "description/rigid_body.h"
#include "description/structure_hash.h"
#include "generator/c_printer.h"
#include "generator/c_writer.h"
#include "generator/sincos_pass.h"
#include "generator/templates.h"
#include "runtime/model/kernel_registry.h"

namespace underact::gen {

const char* const kGeneratorVersion = description::kUnderactVersion;

namespace mustache = kainjow::mustache;

namespace {

std::string join(const std::vector<int>& v) {
  std::string s;
  for (int x : v) s += (s.empty() ? "" : ", ") + std::to_string(x);
  return s;
}

// `lines` after `(void)x;` for each argument the kernel does not read (p when baked, say), so the
// compiler does not warn.
std::vector<std::string> with_unused_marked(const Kernel& k, std::vector<std::string> lines) {
  std::vector<std::string> unused;
  auto reads = [&lines](const std::string& token) {
    return std::any_of(lines.begin(), lines.end(),
                       [&](const std::string& l) { return l.find(token) != std::string::npos; });
  };
  if (!reads("p->")) unused.push_back("(void)p;");
  for (const auto& in : k.inputs)
    if (!reads(in.name + "[")) unused.push_back(fmt::format("(void){};", in.name));
  lines.insert(lines.begin(), unused.begin(), unused.end());
  return lines;
}

std::string plural(int count, const char* one, const char* many) {
  return fmt::format("{} {}", count, count == 1 ? one : many);
}

}  // namespace

const model::KernelInfo* registry_entry(const std::string& name) {
  for (const model::KernelInfo& e : model::kKernels)
    if (name == e.name) return &e;
  return nullptr;
}

bool has_batch_form(const Kernel& k) {
  const model::KernelInfo* e = registry_entry(k.name);
  return e && e->batch;
}

namespace {

// NAME_table.c's wrapper of registry kernel `e` (its batched form with `batch`) for robot
// `robot`, taking the table's void* p. The laws' wrappers name their acceleration acc and their
// torque tau (one shape for the three). On one line where that fits, else the call wrapped
// after its '(' as the head is, as clang-format lays them out.
std::string table_wrapper(const std::string& robot, const model::KernelInfo& e, bool batch) {
  std::vector<std::string> params{"const void* p"}, args{"(const P*)p"};
  if (batch) {
    params.push_back("int count");
    args.push_back("count");
  }
  const int inputs = model::array_count(e.inputs), outputs = model::array_count(e.outputs);
  for (int i = 0; i < inputs + outputs; ++i) {
    const bool input = i < inputs;
    std::string name(model::array_name(input ? e.inputs : e.outputs, input ? i : i - inputs));
    if (e.status) name = input ? (i < 2 ? name : "acc") : "tau";
    params.push_back(fmt::format("{}double* {}", input ? "const " : "", name));
    args.push_back(name);
  }
  if (batch && e.status) {
    params.push_back("int* status");
    args.push_back("status");
  }
  const std::string suffix = batch ? "_batch" : "";
  const std::string head =
      fmt::format("static {} w_{}{}(", e.status ? "int" : "void", e.name, suffix);
  const std::string callee =
      fmt::format("{}{}_{}{}(", e.status ? "return " : "", robot, e.name, suffix);
  std::string call = callee;
  for (std::size_t i = 0; i < args.size(); ++i) call += (i == 0 ? "" : ", ") + args[i];
  call += ");";
  std::string one_line = head;
  for (std::size_t i = 0; i < params.size(); ++i) one_line += (i == 0 ? "" : ", ") + params[i];
  one_line += ") { " + call + " }";
  if (one_line.size() <= kColumns) return one_line;
  return function_head(head, params, " {") + "\n" + function_head("  " + callee, args, ";") + "\n}";
}

}  // namespace

TableEntries table_entries(const std::string& robot, bool spatial, bool has_cartesian,
                           bool derivatives, bool regressor) {
  TableEntries t;
  // The wrappers of the kernels the arm has, scalar then batched.
  for (bool batch : {false, true})
    for (const model::KernelInfo& e : model::kKernels)
      if (model::kernel_available(e, spatial, has_cartesian, derivatives, regressor) &&
          (!batch || e.batch))
        t.wrappers += (t.wrappers.empty() ? "" : "\n") + table_wrapper(robot, e, batch);
  // The table's pointers, in the order of underact_kernel_table: the scalar kernels, then the
  // batched forms; NULL, set off by an empty line before it, for a kernel the arm does not
  // have.
  std::vector<std::string> lines;
  for (bool batch : {false, true})
    for (const model::KernelInfo& e : model::kKernels)
      if (!batch || e.batch) {
        const bool present =
            model::kernel_available(e, spatial, has_cartesian, derivatives, regressor);
        if (!present) lines.push_back("");
        lines.push_back(present ? fmt::format("    w_{}{},", e.name, batch ? "_batch" : "")
                                : std::string("    NULL,"));
      }
  for (const std::string& l : lines) t.pointers += (t.pointers.empty() ? "" : "\n") + l;
  return t;
}

std::string kernel_declaration(const std::string& robot, const Kernel& k, const std::string& suffix,
                               bool batch, bool definition) {
  // The batched forms' pointers do not alias (restrict): so the compiler vectorises the loop.
  const std::string ptr = batch ? "* UNDERACT_RESTRICT " : "* ";
  std::vector<std::string> args{fmt::format("const {}_params{}p", robot, ptr)};
  if (batch) args.push_back("int count");
  for (const auto& in : k.inputs) args.push_back(fmt::format("const double{}{}", ptr, in.name));
  for (const auto& out : k.outputs) args.push_back(fmt::format("double{}{}", ptr, out.name));
  if (batch && k.returns_status) args.push_back(fmt::format("int{}status", ptr));
  // The derivative kernels' batched forms, several times the others' size, are compiled once
  // (for the baseline), not for every target_clones target (docs/generator.md, "Derivative
  // kernels": cloned, they more than doubled the iiwa7's compile time again).
  const model::KernelInfo* e = registry_entry(k.name);
  const bool once = e && e->available == model::Availability::derivatives;
  const std::string head =
      fmt::format("{}{} {}_{}{}(",
                  batch && definition ? (once ? "UNDERACT_BATCH_ONCE " : "UNDERACT_BATCH ") : "",
                  k.returns_status ? "int" : "void", robot, k.name, batch ? "_batch" : "");
  return function_head(head, args, suffix);
}

std::vector<std::string> statement_values(const Kernel& k, const ModelSymbols& sym) {
  const CPrinter printer(sym.c_names);
  std::vector<std::string> values;
  for (const auto& s : k.body)
    values.push_back(s.kind == Statement::Kind::assign ? printer.print(s.value) : "");
  return values;
}

TrigBlock trig_block(const Kernel& k, const ModelSymbols& sym) {
  // The optimiser's sin/cos pass decides; this writes its angles and lanes as C.
  const SincosPlan plan = plan_sincos(k);
  TrigBlock t;
  t.width = plan.width;
  if (t.width == 0) return t;
  t.hoisted = plan.hoisted;
  const CPrinter printer(sym.c_names);
  for (const ex& a : plan.angles) t.angles.push_back(printer.print(a));
  for (const auto& [i, use] : plan.uses)
    t.replaced[i] = fmt::format("{}[{}]", use.sine ? "sine" : "cosine", use.lane);
  return t;
}

std::vector<std::string> kernel_body(const std::string& robot, const Kernel& k,
                                     const ModelSymbols& sym,
                                     const std::vector<std::string>& values,
                                     const TrigBlock& trig) {
  const CPrinter printer(sym.c_names);
  std::vector<std::string> lines;
  std::vector<std::string> zero_outputs;
  for (const auto& out : k.outputs)
    for (std::size_t i = 0; i < out.elements.size(); ++i)
      zero_outputs.push_back(fmt::format("{}[{}] = 0.0;", out.name, i));
  // Every sin and cos in one call (docs/generator.md, "Trigonometry"): first the angles.
  auto assign = [&](std::size_t i, const std::string& value) {
    lines.push_back(
        wrap_statement(fmt::format("const double {} = ", k.body[i].target.get_name()), value, 2));
  };
  if (trig.width > 0) {
    for (std::size_t i : trig.hoisted) assign(i, values[i]);
    lines.push_back(fmt::format("double angle[{0}], sine[{0}], cosine[{0}];", trig.width));
    for (int j = 0; j < trig.width; ++j)  // padded with zeros to the call's width
      lines.push_back(
          wrap_statement(fmt::format("angle[{}] = ", j),
                         j < static_cast<int>(trig.angles.size()) ? trig.angles[j] : "0.0", 2));
    lines.push_back(fmt::format("{}_sincos{}(angle, sine, cosine);", robot, trig.width));
  }
  const std::set<std::size_t> hoisted(trig.hoisted.begin(), trig.hoisted.end());
  for (std::size_t i = 0; i < k.body.size(); ++i) {
    const Statement& s = k.body[i];
    if (hoisted.count(i)) continue;
    if (auto r = trig.replaced.find(i); r != trig.replaced.end()) {
      assign(i, r->second);
    } else if (s.kind == Statement::Kind::assign) {
      assign(i, values[i]);
    } else {  // guard: a singular matrix gives zero outputs and status 1
      lines.push_back(
          fmt::format("if (!(fabs({}) > {})) {{", printer.print(s.value), printer.print(s.bound)));
      for (const auto& z : zero_outputs) lines.push_back("  " + z);
      lines.push_back("  return 1;");
      lines.push_back("}");
    }
  }
  for (const auto& out : k.outputs)
    for (std::size_t i = 0; i < out.elements.size(); ++i)
      lines.push_back(
          wrap_statement(fmt::format("{}[{}] = ", out.name, i), printer.print(out.elements[i]), 2));
  if (k.returns_status) lines.push_back("return 0;");
  return with_unused_marked(k, std::move(lines));
}

std::vector<std::string> kernel_batch_body(const Kernel& k, const ModelSymbols& sym,
                                           const std::vector<std::string>& values) {
  // Inputs and outputs in structure-of-arrays layout: element i of state k at [i * count + k].
  auto at = [](const std::string& array, std::size_t i) {
    return i == 0   ? fmt::format("{}[k]", array)
           : i == 1 ? fmt::format("{}[count + k]", array)
                    : fmt::format("{}[{} * count + k]", array, i);
  };
  std::map<ex, std::string, GiNaC::ex_is_less> names = sym.c_names;
  std::set<ex, GiNaC::ex_is_less> inputs;
  for (const auto& in : k.inputs)
    for (std::size_t i = 0; i < in.elements.size(); ++i) {
      names[in.elements[i]] = at(in.name, i);
      inputs.insert(in.elements[i]);
    }
  const CPrinter printer(names, true);
  // A value that reads an input, or has a loop form (sin, max), is printed again.
  std::function<bool(const ex&)> differs = [&](const ex& e) {
    if (GiNaC::is_a<symbol>(e)) return inputs.count(e) > 0;
    if (GiNaC::is_a<GiNaC::function>(e)) {
      const std::string f = GiNaC::ex_to<GiNaC::function>(e).get_name();
      if (f == "sin" || f == "fmax2") return true;
    }
    for (std::size_t i = 0; i < e.nops(); ++i)
      if (differs(e.op(i))) return true;
    return false;
  };
  std::vector<std::string> lines;
  if (k.returns_status) lines.push_back("int failed = 0;");
  // No state's iteration depends on another's (GCC cannot prove it for [i * count + k]).
  lines.push_back("UNDERACT_SIMD_LOOP");
  lines.push_back("for (int k = 0; k < count; ++k) {");
  std::vector<std::string> flags;
  for (std::size_t i = 0; i < k.body.size(); ++i) {
    const Statement& s = k.body[i];
    if (s.kind == Statement::Kind::assign) {
      lines.push_back(wrap_statement(fmt::format("  const double {} = ", s.target.get_name()),
                                     differs(s.value) ? printer.print(s.value) : values[i], 2));
    } else {  // a guard: this state's flag, its outputs zeroed at the end
      flags.push_back(fmt::format("g{}", flags.size()));
      lines.push_back(wrap_statement(
          fmt::format("  const int {} = ", flags.back()),
          fmt::format("!(fabs({}) > {})", printer.print(s.value), printer.print(s.bound)), 2));
    }
  }
  std::string fail;
  for (const auto& f : flags) fail += (fail.empty() ? "" : " | ") + f;
  if (k.returns_status)
    lines.push_back(wrap_statement("  const int fail = ", fail.empty() ? "0" : fail, 2));
  for (const auto& out : k.outputs)
    for (std::size_t i = 0; i < out.elements.size(); ++i) {
      const std::string v = printer.print(out.elements[i]);
      lines.push_back(wrap_statement(fmt::format("  {} = ", at(out.name, i)),
                                     flags.empty() ? v : "fail ? 0.0 : " + v, 2));
    }
  if (k.returns_status) {
    lines.push_back("  status[k] = fail;");
    lines.push_back("  failed += fail;");
  }
  lines.push_back("}");
  if (k.returns_status) lines.push_back("return failed;");
  return with_unused_marked(k, std::move(lines));
}

std::vector<GeneratedFile> emit(const description::RobotSpec& spec, const ModelSymbols& sym,
                                const std::vector<Kernel>& optimised,
                                const std::vector<OpCount>& ops, bool derivatives, bool regressor) {
  mustache::data d;
  std::string upper = spec.name;
  std::transform(upper.begin(), upper.end(), upper.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  d.set("name", spec.name);
  d.set("upper", upper);
  d.set("version", kGeneratorVersion);
  d.set("structure_hash", description::structure_hash(spec));
  d.set("table_header", std::string(kKernelTableHeader));
  d.set("spec_file", std::filesystem::path(spec.file).filename().string());
  d.set("dof", std::to_string(spec.dof()));
  d.set("actuated", std::to_string(spec.actuated_count()));
  d.set("passive", std::to_string(spec.passive_count()));
  d.set("has_passive", spec.passive_count() > 0 ? mustache::data::type::bool_true
                                                : mustache::data::type::bool_false);
  std::vector<int> passive;
  for (int i = 0; i < spec.dof(); ++i)
    if (!spec.joints[i].actuated) passive.push_back(i);
  d.set("passive_joints", "{" + join(passive) + "}");
  d.set("has_cartesian", spec.has_cartesian() ? "1" : "0");
  d.set("has_cartesian_table",
        spec.has_cartesian() ? mustache::data::type::bool_true : mustache::data::type::bool_false);
  d.set("baked_flag", sym.baked ? "1" : "0");
  d.set("baked", sym.baked ? mustache::data::type::bool_true : mustache::data::type::bool_false);
  d.set("controlled", "{" + join(spec.controlled) + "}");
  d.set("actuated_joints", "{" + join(spec.actuated_joints()) + "}");
  d.set("cartesian", "{" + join(spec.cartesian) + "}");

  mustache::data defaults{mustache::data::type::list};
  auto add_element = [&](const std::string& element, double value) {
    mustache::data row;
    row.set("element", element);
    row.set("value", CPrinter::number(GiNaC::ex_to<GiNaC::numeric>(exact_number(value))));
    defaults.push_back(row);
  };
  auto add_default = [&](const char* field, int index, double value) {
    add_element(fmt::format("{}[{}]", field, index), value);
  };
  const auto flag = [](bool b) {
    return b ? mustache::data::type::bool_true : mustache::data::type::bool_false;
  };
  d.set("spatial", flag(spec.spatial));
  d.set("planar", flag(!spec.spatial));
  d.set("task_rows", std::to_string(model::task_rows(spec.spatial)));
  if (spec.spatial) {
    // docs/abi.md, "Spatial arms": per link the mass, the first moment m c (3) and the inertia
    // about the link frame's origin (6), the linear form the runtime converts to (the same
    // function, so the spec's values here are the runtime's bit for bit), gravity (3); the
    // geometry is built into the kernels.
    const int n = spec.dof();
    d.set("params_fields",
          fmt::format("double mass[{0}], first_moment[{0}][3], origin_inertia[{0}][6], gravity[3];",
                      n));
    std::vector<description::LinearInertia> bodies;
    for (const auto& j : spec.joints)
      bodies.push_back(description::linear_inertia(j.link.mass, j.spatial.com, j.spatial.inertia));
    for (int i = 0; i < n; ++i) add_default("mass", i, bodies[i].mass);
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k)
        add_element(fmt::format("first_moment[{}][{}]", i, k), bodies[i].first_moment[k]);
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < 6; ++k)
        add_element(fmt::format("origin_inertia[{}][{}]", i, k), bodies[i].origin_inertia[k]);
    for (int k = 0; k < 3; ++k) add_default("gravity", k, spec.gravity3[k]);
  } else {
    d.set("params_fields",
          fmt::format("double mass[{0}], inertia[{0}], length[{0}], com[{0}], gravity[2];",
                      spec.dof()));
  }
  for (int i = 0; i < spec.dof() && !spec.spatial; ++i)
    add_default("mass", i, spec.joints[i].link.mass);
  if (!spec.spatial) {
    for (int i = 0; i < spec.dof(); ++i) add_default("inertia", i, spec.joints[i].link.inertia);
    for (int i = 0; i < spec.dof(); ++i) add_default("length", i, spec.joints[i].link.length);
    for (int i = 0; i < spec.dof(); ++i) add_default("com", i, spec.joints[i].link.com);
    add_default("gravity", 0, spec.gravity[0]);
    add_default("gravity", 1, spec.gravity[1]);
  }
  // The general geometry (docs/abi.md, "Parameters"): the kinds of offset the spec has follow
  // gravity in NAME_params, in this order; the axis signs are built into the kernels.
  d.set("geometry", flag(!spec.spatial && spec.has_general_geometry()));
  std::string fields, axes;
  std::vector<std::string> kinds;
  for (const auto& kind : description::kOffsetKinds) {
    if (spec.spatial || !(spec.*kind.present)()) continue;
    fields += fmt::format("{}{}[{}]", fields.empty() ? "" : ", ", kind.field, spec.dof());
    kinds.push_back(fmt::format("{} ({})", kind.field, kind.what));
    for (int i = 0; i < spec.dof(); ++i) add_default(kind.field, i, kind.value(spec.joints[i]));
  }
  for (const auto& j : spec.joints) axes += fmt::format("{}{}", axes.empty() ? "" : ", ", j.axis);
  d.set("geometry_fields", fields);
  d.set("geometry_params",
        fields.empty() ? mustache::data::type::bool_false : mustache::data::type::bool_true);
  std::string held;
  for (std::size_t k = 0; k < kinds.size(); ++k)
    held += (k == 0 ? "" : k + 1 == kinds.size() ? " and " : ", ") + kinds[k];
  d.set("geometry_comment",
        comment_lines(fmt::format(
            "General geometry (docs/spec.md, \"Frames\"): link i's angle is theta_i = theta_(i-1) "
            "+ a_i q_i + o_i, with the axis signs a = ({}) built in, and phi = theta_n; tau_i is "
            "the generalised force conjugate to q_i. {}",
            axes,
            held.empty() ? std::string("The offsets are all zero and not in p.")
                         : fmt::format("p also holds {}; the kinds of offset the spec does not use "
                                       "are zero and not in p.",
                                       held))));
  d.set("defaults", defaults);

  mustache::data kernels{mustache::data::type::list};
  auto add_kernel = [&](const Kernel& k, bool batch, const std::vector<std::string>& comment,
                        const std::vector<std::string>& body) {
    mustache::data kd;
    kd.set("declaration", kernel_declaration(spec.name, k, " UNDERACT_NOEXCEPT;", batch));
    kd.set("definition", kernel_declaration(spec.name, k, " UNDERACT_NOEXCEPT {", batch, true));
    kd.set("header_comment", block_comment({comment.front()}, "/**"));
    kd.set("source_comment", block_comment(comment));
    std::string text;  // the body's lines, indented (one string: rendering a list is slow)
    for (const auto& l : body) text += "  " + l + "\n";
    kd.set("body", text);
    kernels.push_back(kd);
  };
  std::vector<std::vector<std::string>> values;  // per kernel, for its scalar and batched bodies
  std::set<int> widths;                          // of the NAME_sincosW the scalar kernels call
  for (std::size_t i = 0; i < optimised.size(); ++i) {
    const Kernel& k = optimised[i];
    const OpCount& c = ops[i];
    const std::string counts = fmt::format(
        "{}, {}, {}, {}, {} fabs/fmax/selects/guards.", plural(c.add, "addition", "additions"),
        plural(c.mul, "multiplication", "multiplications"), plural(c.div, "division", "divisions"),
        plural(c.trig, "sin/cos", "sin/cos"), c.other);
    values.push_back(statement_values(k, sym));
    const TrigBlock trig = trig_block(k, sym);
    add_kernel(k, false, {k.summary + ".", counts},
               kernel_body(spec.name, k, sym, values.back(), trig));
    widths.insert(trig.width);
  }
  widths.erase(0);
  mustache::data sincos{mustache::data::type::list};
  for (int w : widths) {
    mustache::data row;
    row.set("width", std::to_string(w));
    row.set("head",
            function_head(fmt::format("static UNDERACT_SINCOS void {}_sincos{}(", spec.name, w),
                          {"const double* UNDERACT_RESTRICT x", "double* UNDERACT_RESTRICT s",
                           "double* UNDERACT_RESTRICT c"},
                          " {"));
    sincos.push_back(row);
  }
  d.set("sincos", sincos);
  d.set("has_sincos",
        widths.empty() ? mustache::data::type::bool_false : mustache::data::type::bool_true);
  for (std::size_t i = 0; i < optimised.size(); ++i) {
    const Kernel& k = optimised[i];
    if (!has_batch_form(k)) continue;
    const std::string summary = fmt::format(
        "{}_{} over count states, structure of arrays (element i of state k at "
        "[i * count + k]){}.",
        spec.name, k.name,
        k.returns_status ? "; status[k] is state k's status, the return value how "
                           "many are 1"
                         : "");
    add_kernel(k, true, {summary}, kernel_batch_body(k, sym, values[i]));
  }
  d.set("kernels", kernels);
  const TableEntries table =
      table_entries(spec.name, spec.spatial, spec.has_cartesian(), derivatives, regressor);
  d.set("table_wrappers", table.wrappers);
  d.set("table_pointers", table.pointers);

  std::vector<GeneratedFile> files;
  for (const auto& [suffix, text] :
       {std::pair{".h", kRobotHeaderTemplate}, std::pair{".c", kRobotSourceTemplate},
        std::pair{"_table.c", kRobotTableTemplate}}) {
    mustache::mustache tmpl{std::string(text)};
    if (!tmpl.is_valid()) throw std::logic_error("template: " + tmpl.error_message());
    files.push_back({spec.name + suffix, tmpl.render(d)});
  }
  return files;
}

}  // namespace underact::gen
