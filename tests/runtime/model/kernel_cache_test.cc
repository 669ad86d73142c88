// Generated kernels for a spec that is not compiled in (runtime/model/kernel_cache.h), through
// the command line as a user meets them: generated and cached on first use, loaded after, equal
// to the numeric model; explicit objects (--kernels); and every way an object or the tools can
// be wrong, each with its message and exit code and nothing half-written in the cache.
#include "runtime/model/kernel_cache.h"

#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "description/robot_spec.h"
#include "description/structure_hash.h"
#include "tests/support/run_command.h"

using underact::testing::read_file;
using underact::testing::run_command;
using underact::testing::temp_dir;
using underact::testing::write_file;
namespace fs = std::filesystem;

namespace {

using underact::testing::kUnderact;
const std::string kGen = underact::testing::kGeneratorProgram;
const std::string kArm = UNDERACT_SOURCE_DIR "/examples/common/myarm.yaml";
const std::string kScenario = UNDERACT_SOURCE_DIR "/examples/common/myarm-joint.yaml";
const std::string kState =
    " --q 0.3,-0.6,0.2 --qd 0.1,0,-0.2 --qc-dd 1,-0.5 --qa-dd 0.2,0.3 --xa-dd 0.1,0.4";

std::string with_cache(const std::string& cache, const std::string& command) {
  return "UNDERACT_CACHE_DIR=" + cache + " " + command;
}

/// The cache's files, but for the objects: no temporaries may stay behind.
std::vector<std::string> cache_files(const std::string& cache) {
  std::vector<std::string> names;
  if (fs::exists(cache))
    for (const auto& e : fs::directory_iterator(cache))
      names.push_back(e.path().filename().string());
  return names;
}

/// Where the cache keeps the object of `spec` built with this process's $CC.
std::string cached_object(const std::string& cache, const underact::description::RobotSpec& spec) {
  return cache + "/" + fs::path(underact::model::cached_kernel_path(spec)).filename().string();
}

void check_same(const nlohmann::json& a, const nlohmann::json& b) {
  for (const char* key : {"M", "b", "x", "J", "Jdot_qd"}) {
    const auto fa = a[key].flatten(), fb = b[key].flatten();
    REQUIRE(fa.size() == fb.size());
    for (auto it = fa.begin(); it != fa.end(); ++it)
      CHECK(it.value().get<double>() == Approx(fb[it.key()].get<double>()).margin(1e-10));
  }
  for (const char* law : {"joint_torque", "braked_torque", "cartesian_torque"}) {
    CHECK(a[law]["status"] == b[law]["status"]);
    for (std::size_t i = 0; i < a[law]["tau"].size(); ++i)
      CHECK(a[law]["tau"][i].get<double>() == Approx(b[law]["tau"][i].get<double>()).margin(1e-10));
  }
}

}  // namespace

TEST_CASE("a spec that is not compiled in: generated, cached, loaded, equal to numeric",
          "[model][kernel_cache]") {
  const std::string cache = temp_dir() + "/cache";
  const auto spec = underact::description::load_robot_spec(kArm);
  const std::string object = cached_object(cache, spec);
  const auto first =
      run_command(with_cache(cache, kUnderact + " eval " + kArm + kState + " --backend generated"));
  INFO(first.err);
  REQUIRE(first.exit_code == 0);
  REQUIRE(fs::exists(object));
  CHECK(cache_files(cache) == std::vector<std::string>{fs::path(object).filename().string()});
  const auto written = fs::last_write_time(object);
  const auto again = run_command(with_cache(cache, kUnderact + " eval " + kArm + kState));
  REQUIRE(again.exit_code == 0);
  CHECK(fs::last_write_time(object) == written);  // loaded, not rebuilt
  CHECK(again.out == first.out);
  const auto numeric = run_command(kUnderact + " eval " + kArm + kState + " --backend numeric");
  REQUIRE(numeric.exit_code == 0);
  check_same(nlohmann::json::parse(first.out), nlohmann::json::parse(numeric.out));

  // simulate runs the arm on them: the summary says so, and agrees with the numeric model.
  const std::string out = temp_dir();
  const auto gen =
      run_command(with_cache(cache, kUnderact + " simulate " + kScenario + " --out " + out + "/g"));
  const auto num =
      run_command(kUnderact + " simulate " + kScenario + " --backend numeric --out " + out + "/n");
  REQUIRE(gen.exit_code == 0);
  REQUIRE(num.exit_code == 0);
  const auto g = nlohmann::json::parse(gen.out), n = nlohmann::json::parse(num.out);
  CHECK(g["backend"] == "generated");
  CHECK(n["backend"] == "numeric");
  CHECK(g["converged"] == n["converged"]);
  CHECK(g["brake_times_s"][0].get<double>() ==
        Approx(n["brake_times_s"][0].get<double>()).margin(2e-3));
}

TEST_CASE("explicit kernel objects: one of underact-gen --shared, and objects that do not fit",
          "[model][kernel_cache]") {
  const std::string dir = temp_dir();
  REQUIRE(run_command(kGen + " " + kArm + " -o " + dir + "/mine --shared").exit_code == 0);
  const std::string mine = dir + "/mine/myarm.so";
  const auto ok = run_command(kUnderact + " eval " + kArm + kState + " --kernels " + mine);
  INFO(ok.err);
  REQUIRE(ok.exit_code == 0);
  const auto numeric = run_command(kUnderact + " eval " + kArm + kState + " --backend numeric");
  check_same(nlohmann::json::parse(ok.out), nlohmann::json::parse(numeric.out));

  // Another robot's object.
  REQUIRE(
      run_command(kGen + " " + UNDERACT_SOURCE_DIR "/robots/arm3.yaml -o " + dir + "/arm3 --shared")
          .exit_code == 0);
  auto r =
      run_command(kUnderact + " eval " + kArm + kState + " --kernels " + dir + "/arm3/arm3.so");
  CHECK(r.exit_code == 2);
  CHECK(r.err == "underact: error: " + dir +
                     "/arm3/arm3.so: has no 'myarm_kernel_table': not the kernels of 'myarm'\n");
  CHECK(r.out.empty());

  // A stale object: generated from the same arm with another q_c.
  std::string text = read_file(kArm);
  text.replace(text.find("controlled: [elbow, wrist]"), 26, "controlled: [shoulder, elbow]");
  write_file(dir + "/other.yaml", text);
  REQUIRE(run_command(kGen + " " + dir + "/other.yaml -o " + dir + "/other --shared").exit_code ==
          0);
  r = run_command(kUnderact + " eval " + kArm + kState + " --kernels " + dir + "/other/myarm.so");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find(dir + "/other/myarm.so: not usable for the spec " + kArm +
                   ": it was generated for another structure of 'myarm'") != std::string::npos);

  // A truncated object, and a file that is no object at all.
  const std::string so = read_file(mine);
  write_file(dir + "/cut.so", so.substr(0, so.size() / 3));
  r = run_command(kUnderact + " eval " + kArm + kState + " --kernels " + dir + "/cut.so");
  CHECK(r.exit_code == 2);
  CHECK(r.err.rfind("underact: error: " + dir + "/cut.so: not a loadable kernel object: ", 0) == 0);
  for (double kept : {0.01, 0.2, 0.6, 0.9, 0.999}) {  // dlopen of a cut object would die of SIGBUS
    write_file(dir + "/cut.so", so.substr(0, static_cast<std::size_t>(kept * so.size())));
    r = run_command(kUnderact + " eval " + kArm + kState + " --kernels " + dir + "/cut.so");
    INFO(kept << ": " << r.err);
    CHECK(r.exit_code == 2);
  }
  r = run_command(kUnderact + " eval " + kArm + kState + " --kernels " + dir + "/missing.so");
  CHECK(r.exit_code == 2);
  CHECK(r.err == "underact: error: " + dir +
                     "/missing.so: no such kernel object (a file from underact-gen --shared)\n");
}

TEST_CASE("underact-gen --shared links libmvec where the platform has it, else plain C",
          "[model][kernel_cache]") {
  const std::string dir = temp_dir();
  auto needed = [](const std::string& object) {  // the dynamic section: its NEEDED libraries
    return run_command("readelf -d " + object).out;
  };
  REQUIRE(run_command(kGen + " " + kArm + " -o " + dir + "/vector --shared").exit_code == 0);
#if defined(__x86_64__) && defined(__GLIBC__)
  CHECK(needed(dir + "/vector/myarm.so").find("libmvec") != std::string::npos);
#endif
  // A C compiler whose link refuses -lmvec: the plain build, with the same numbers.
  write_file(dir + "/cc",
             "#!/bin/sh\nfor a in \"$@\"; do [ \"$a\" = -lmvec ] && exit 1; done\n"
             "exec cc \"$@\"\n");
  fs::permissions(dir + "/cc", fs::perms::owner_all);
  const auto r =
      run_command("CC=" + dir + "/cc " + kGen + " " + kArm + " -o " + dir + "/plain --shared");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(needed(dir + "/plain/myarm.so").find("libmvec") == std::string::npos);
  const auto numeric = run_command(kUnderact + " eval " + kArm + kState + " --backend numeric");
  for (const char* object : {"/vector/myarm.so", "/plain/myarm.so"}) {
    const auto e = run_command(kUnderact + " eval " + kArm + kState + " --kernels " + dir + object);
    INFO(object << ": " << e.err);
    REQUIRE(e.exit_code == 0);
    check_same(nlohmann::json::parse(e.out), nlohmann::json::parse(numeric.out));
  }
}

TEST_CASE("the cache is keyed by how an object is built: a change of compiler or flags rebuilds",
          "[model][kernel_cache]") {
  const std::string dir = temp_dir(), cache = dir + "/cache";
  const auto spec = underact::description::load_robot_spec(kArm);
  // What an older underact-gen --shared left in the cache: built without libmvec, under the
  // name the cache gave every object then (the spec's structure hash alone).
  const std::string old_name = "myarm-" + underact::description::structure_hash(spec) + ".so";
  auto objects = [&] {  // the cache's objects, but for the old one
    std::vector<std::string> names;
    for (const std::string& name : cache_files(cache))
      if (name != old_name) names.push_back(name);
    return names;
  };
  write_file(dir + "/plain-cc",
             "#!/bin/sh\nfor a in \"$@\"; do [ \"$a\" = -lmvec ] && exit 1; done\n"
             "exec cc \"$@\"\n");
  fs::permissions(dir + "/plain-cc", fs::perms::owner_all);
  REQUIRE(
      run_command("CC=" + dir + "/plain-cc " + kGen + " " + kArm + " -o " + dir + "/plain --shared")
          .exit_code == 0);
  fs::create_directories(cache);
  fs::copy_file(dir + "/plain/myarm.so", cache + "/" + old_name);
  auto r =
      run_command(with_cache(cache, kUnderact + " eval " + kArm + kState + " --backend generated"));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  // Not taken: the object is built again with today's flags.
  REQUIRE(objects().size() == 1);
  const std::string built = cache + "/" + objects()[0];
  CHECK(built == cached_object(cache, spec));
#if defined(__x86_64__) && defined(__GLIBC__)
  CHECK(run_command("readelf -d " + built).out.find("libmvec") != std::string::npos);
#endif
  const auto written = fs::last_write_time(built);
  r = run_command(with_cache(cache, kUnderact + " eval " + kArm + kState + " --backend generated"));
  REQUIRE(r.exit_code == 0);
  CHECK(objects() == std::vector<std::string>{fs::path(built).filename().string()});
  CHECK(fs::last_write_time(built) == written);  // the same flags: loaded, not rebuilt

  // Another C compiler command ($CC): another object; the first one stays for its compiler.
  write_file(dir + "/other-cc",
             "#!/bin/sh\necho run >> " + dir + "/other-cc.log\nexec cc \"$@\"\n");
  fs::permissions(dir + "/other-cc", fs::perms::owner_all);
  const std::string other = "CC=" + dir + "/other-cc ";
  r = run_command(other +
                  with_cache(cache, kUnderact + " eval " + kArm + kState + " --backend generated"));
  REQUIRE(r.exit_code == 0);
  CHECK(fs::exists(dir + "/other-cc.log"));  // compiled with it
  CHECK(objects().size() == 2);
  const std::string log = read_file(dir + "/other-cc.log");
  r = run_command(other +
                  with_cache(cache, kUnderact + " eval " + kArm + kState + " --backend generated"));
  REQUIRE(r.exit_code == 0);
  CHECK(read_file(dir + "/other-cc.log") == log);  // cached: not compiled again
  CHECK(objects().size() == 2);
}

TEST_CASE("a bad cached object is rebuilt, tools that fail fall back or fail as asked",
          "[model][kernel_cache]") {
  const std::string cache = temp_dir() + "/cache";
  const auto spec = underact::description::load_robot_spec(kArm);
  const std::string object = cached_object(cache, spec);
  fs::create_directories(cache);
  write_file(object, "not an ELF file");
  auto r =
      run_command(with_cache(cache, kUnderact + " eval " + kArm + kState + " --backend generated"));
  CHECK(r.exit_code == 0);
  CHECK(r.err.find("underact: warning: rebuilding a bad cached kernel object: " + object) == 0);
  CHECK(read_file(object).substr(1, 3) == "ELF");

  // An unwritable cache folder (below a regular file): an error when asked for generated
  // kernels, else one warning and the numeric model.
  const std::string blocked = temp_dir() + "/file";
  write_file(blocked, "");
  r = run_command(with_cache(blocked + "/cache",
                             kUnderact + " eval " + kArm + kState + " --backend generated"));
  CHECK(r.exit_code == 1);
  CHECK(r.err.rfind(
            "underact: failure: cannot write the kernel cache folder '" + blocked + "/cache'", 0) ==
        0);
  r = run_command(with_cache(blocked + "/cache",
                             kUnderact + " simulate " + kScenario + " --out " + temp_dir()));
  CHECK(r.exit_code == 0);
  CHECK(nlohmann::json::parse(r.out)["backend"] == "numeric");
  CHECK(r.err.rfind("underact: warning: using the numeric model for 'myarm': cannot write the "
                    "kernel cache folder",
                    0) == 0);
  CHECK(r.err.find("warning", 11) == std::string::npos);  // once, though three models were made

  // No C compiler, and one that fails: nothing is left in the cache.
  const std::string fresh = temp_dir() + "/cache";
  r = run_command("CC=/nonexistent/cc " +
                  with_cache(fresh, kUnderact + " eval " + kArm + kState + " --backend generated"));
  CHECK(r.exit_code == 1);
  CHECK(r.err.find("no C compiler '/nonexistent/cc' on the PATH (set CC)") != std::string::npos);
  CHECK(cache_files(fresh).empty());
  r = run_command("CC=false " +
                  with_cache(fresh, kUnderact + " eval " + kArm + kState + " --backend generated"));
  CHECK(r.exit_code == 1);
  CHECK(r.err.find("'false' failed to compile") != std::string::npos);
  CHECK(cache_files(fresh).empty());
  r = run_command("CC=false " + with_cache(fresh, kUnderact + " eval " + kArm + kState));
  CHECK(r.exit_code == 0);
  CHECK(r.err.rfind(
            "underact: warning: using the numeric model for 'myarm': generating the kernels of",
            0) == 0);
}

TEST_CASE("processes that build the same spec at once share one whole object",
          "[model][kernel_cache]") {
  const std::string cache = temp_dir() + "/cache", out = temp_dir();
  std::string cmd;
  for (int k = 0; k < 3; ++k)
    cmd += with_cache(cache, kUnderact + " eval " + kArm + kState + " --backend generated > " +
                                 out + "/" + std::to_string(k) + ".json") +
           " & ";
  const auto r = run_command(cmd + "wait");
  REQUIRE(r.exit_code == 0);
  CHECK(cache_files(cache).size() == 1);  // the object only: no temporary folder left
  for (int k = 1; k < 3; ++k)
    CHECK(read_file(out + "/" + std::to_string(k) + ".json") == read_file(out + "/0.json"));
}
