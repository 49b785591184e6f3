#include "process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <random>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace bargepilot::tools {

ChildProcess::ChildProcess(std::string name, std::vector<std::string> argv, const std::string& log_file)
    : name_(std::move(name)) {
  if (argv.empty()) throw std::runtime_error("cannot start " + name_ + ": empty command");
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, log_file.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&fa, STDOUT_FILENO, STDERR_FILENO);
  posix_spawn_file_actions_addopen(&fa, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  // Children must die with their default SIGINT/SIGTERM handling, not inherit ours.
  sigset_t def;
  sigemptyset(&def);
  sigaddset(&def, SIGINT);
  sigaddset(&def, SIGTERM);
  sigaddset(&def, SIGPIPE);
  posix_spawnattr_setsigdefault(&attr, &def);
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
  std::vector<char*> args;
  args.reserve(argv.size() + 1);
  for (auto& a : argv) args.push_back(a.data());
  args.push_back(nullptr);
  const int rc = posix_spawn(&pid_, args[0], &fa, &attr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  posix_spawnattr_destroy(&attr);
  if (rc != 0) {
    pid_ = -1;
    throw std::runtime_error("cannot start " + name_ + " (" + argv[0] + "): " + std::strerror(rc));
  }
}

ChildProcess::~ChildProcess() {
  if (pid_ > 0 && !status_) {
    ::kill(pid_, SIGKILL);
    reap(true);
  }
}

void ChildProcess::reap(bool block) {
  if (pid_ <= 0 || status_) return;
  int st = 0;
  const pid_t r = ::waitpid(pid_, &st, block ? 0 : WNOHANG);
  if (r == pid_) {
    if (WIFEXITED(st)) {
      status_ = WEXITSTATUS(st);
    } else if (WIFSIGNALED(st)) {
      status_ = 128 + WTERMSIG(st);
    } else {
      status_ = -1;
    }
  } else if (r < 0 && errno == ECHILD) {
    status_ = -1;
  }
}

bool ChildProcess::running() {
  reap(false);
  return !status_;
}

void ChildProcess::signal(int sig) {
  if (pid_ > 0 && running()) ::kill(pid_, sig);
}

std::optional<int> ChildProcess::wait_for(double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (running()) {
    if (std::chrono::steady_clock::now() >= deadline) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return status_;
}

int ChildProcess::terminate(double timeout_s) {
  signal(SIGTERM);
  if (auto st = wait_for(timeout_s)) return *st;
  signal(SIGKILL);
  reap(true);
  return status_.value_or(-1);
}

std::string find_program(const std::string& program) {
  namespace fs = std::filesystem;
  if (const char* dir = std::getenv("BARGEPILOT_BIN_DIR"); dir && *dir) {
    const fs::path p = fs::path(dir) / program;
    if (fs::exists(p)) return p.string();
  }
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path p = self.parent_path() / program;
    if (fs::exists(p)) return p.string();
  }
  throw std::runtime_error("cannot find " + program + " next to " + self.string() +
                           " or in $BARGEPILOT_BIN_DIR; run 'make build'");
}

std::string isolated_lcm_url() {
  // A port from the pid and a random draw: parallel tests and runs never share one.
  std::random_device rd;
  const int port = 20000 + static_cast<int>((static_cast<unsigned>(getpid()) * 7919u + rd()) % 40000u);
  // A 16 MB receive buffer: a lockstep run moves thousands of datagrams per wall second through
  // every receiver on the group (udpm delivers every channel to every member), and a receiver that
  // is descheduled for a moment must not lose any (the kernel counts ~2 kB per small datagram).
  return "udpm://239.255.76.67:" + std::to_string(port) + "?ttl=0&recv_buf_size=16777216";
}

}  // namespace bargepilot::tools
