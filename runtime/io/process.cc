#include "runtime/io/process.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <sstream>

extern char** environ;

namespace underact::io {

std::string find_program(const std::string& name) {
  if (name.empty()) return {};
  if (name.find('/') != std::string::npos) return ::access(name.c_str(), X_OK) == 0 ? name : "";
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "/usr/local/bin:/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const std::string candidate = (dir.empty() ? "." : dir) + "/" + name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return {};
}

std::vector<std::string> c_compiler() {
  std::vector<std::string> words;
  if (const char* cc = std::getenv("CC")) {
    std::istringstream in(cc);
    for (std::string w; in >> w;) words.push_back(w);
  }
  if (words.empty()) words.push_back("cc");
  return words;
}

std::vector<std::vector<std::string>> shared_object_commands(
    const std::string& object, const std::vector<std::string>& sources) {
  auto command = [&](bool libmvec) {
    std::vector<std::string> argv = c_compiler();
    for (const char* flag : {"-std=c99", "-O3", "-fPIC", "-shared", "-o"}) argv.push_back(flag);
    argv.push_back(object);
    if (libmvec) argv.push_back("-DUNDERACT_LIBMVEC");
    argv.insert(argv.end(), sources.begin(), sources.end());
    if (libmvec) argv.push_back("-lmvec");
    argv.push_back("-lm");
    return argv;
  };
#if defined(__x86_64__) && defined(__GLIBC__)
  return {command(true), command(false)};
#else
  return {command(false)};
#endif
}

ProcessResult run_process(const std::vector<std::string>& argv) {
  ProcessResult r;
  if (argv.empty() || find_program(argv[0]).empty()) return r;
  int pipe_fd[2];
  if (::pipe(pipe_fd) != 0) return r;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addclose(&actions, pipe_fd[0]);
  posix_spawn_file_actions_adddup2(&actions, pipe_fd[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, pipe_fd[1], STDERR_FILENO);
  posix_spawn_file_actions_addclose(&actions, pipe_fd[1]);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int err = posix_spawnp(&pid, argv[0].c_str(), &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(pipe_fd[1]);
  if (err != 0) {
    ::close(pipe_fd[0]);
    return r;
  }
  r.started = true;
  char buf[4096];
  for (;;) {
    const ssize_t got = ::read(pipe_fd[0], buf, sizeof buf);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) break;
    if (r.output.size() < 65536) r.output.append(buf, static_cast<std::size_t>(got));
  }
  ::close(pipe_fd[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

}  // namespace underact::io
