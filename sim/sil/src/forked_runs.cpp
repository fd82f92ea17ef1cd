#include "vservo/sil/forked_runs.hpp"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <string>

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

namespace vservo::sil {

namespace {

// A text field of the line: no tab or newline inside.
std::string field(std::string text) {
  std::replace_if(text.begin(), text.end(), [](char c) { return c == '\t' || c == '\n'; }, ' ');
  return text;
}

std::string encode(int index, const StartOutcome& o) {
  char numbers[256];
  (void)std::snprintf(numbers, sizeof numbers, "%d\t%d\t%d\t%d\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g",
                      o.iterations, o.converged_at, o.settled_at, o.controller_converged ? 1 : 0, o.translation_error_mm,
                      o.rotation_error_deg, o.min_visible_fraction, o.initial_error_norm, o.final_error_norm, o.wall_s);
  return std::to_string(index) + "\t" + (o.success ? "1" : "0") + "\t" + field(o.cause) + "\t" + field(o.detail) +
         "\t" + numbers + "\n";
}

// Returns the run's index; throws on a malformed line.
int decode(const std::string& line, StartOutcome& o) {
  std::istringstream in(line);
  std::string index;
  std::string success;
  std::string converged;
  std::getline(in, index, '\t');
  std::getline(in, success, '\t');
  std::getline(in, o.cause, '\t');
  std::getline(in, o.detail, '\t');
  in >> o.iterations >> o.converged_at >> o.settled_at >> converged >> o.translation_error_mm >> o.rotation_error_deg >>
      o.min_visible_fraction >> o.initial_error_norm >> o.final_error_norm >> o.wall_s;
  if (!in || index.empty()) throw std::runtime_error("a worker sent a malformed result: " + line);
  o.success = success == "1";
  o.controller_converged = converged == "1";
  return std::stoi(index);
}

void write_all(int fd, const std::string& text) {
  std::size_t sent = 0;
  while (sent < text.size()) {
    const ssize_t n = ::write(fd, text.data() + sent, text.size() - sent);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) _exit(3);  // the parent is gone: nobody to report to
    sent += static_cast<std::size_t>(n);
  }
}

StartOutcome run_guarded(const Scenario& scenario, const StartTolerance& tolerance) {
  try {
    return run_start(scenario, tolerance);
  } catch (const std::exception& e) {
    StartOutcome o;
    o.cause = "error";
    o.detail = e.what();
    return o;
  }
}

[[noreturn]] void worker(const std::vector<Scenario>& scenarios, const StartTolerance& tolerance, int first, int step,
                         int fd) {
  for (auto k = static_cast<std::size_t>(first); k < scenarios.size(); k += static_cast<std::size_t>(step)) {
    write_all(fd, encode(static_cast<int>(k), run_guarded(scenarios[k], tolerance)));
  }
  ::close(fd);
  _exit(0);  // no exit handlers or stream flushes of the parent's copies
}

struct Worker {
  pid_t pid = -1;
  int fd = -1;
  std::string pending;
};

std::vector<Worker> start_workers(const std::vector<Scenario>& scenarios, const StartTolerance& tolerance, int jobs) {
  (void)std::fflush(nullptr);  // nothing buffered is written twice
  std::vector<Worker> workers;
  for (int w = 0; w < jobs; ++w) {
    int fds[2];
    if (::pipe(fds) != 0) throw std::runtime_error(std::string("cannot create a pipe: ") + std::strerror(errno));
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error(std::string("cannot start a worker: ") + std::strerror(errno));
    if (pid == 0) {
      ::close(fds[0]);
      for (const Worker& other : workers) ::close(other.fd);
      worker(scenarios, tolerance, w, jobs, fds[1]);
    }
    ::close(fds[1]);
    workers.push_back({pid, fds[0], {}});
  }
  return workers;
}

// Reads what the worker has sent; false at its end of file.
bool drain(Worker& w, std::vector<StartOutcome>& out, std::vector<bool>& seen, int& done, const RunProgress& progress) {
  char buffer[4096];
  const ssize_t n = ::read(w.fd, buffer, sizeof buffer);
  if (n < 0 && errno == EINTR) return true;
  if (n <= 0) return false;
  w.pending.append(buffer, static_cast<std::size_t>(n));
  for (std::size_t end = w.pending.find('\n'); end != std::string::npos; end = w.pending.find('\n')) {
    StartOutcome o;
    const int index = decode(w.pending.substr(0, end), o);
    w.pending.erase(0, end + 1);
    if (index < 0 || static_cast<std::size_t>(index) >= out.size()) throw std::runtime_error("a worker sent an unknown run");
    out[static_cast<std::size_t>(index)] = o;
    seen[static_cast<std::size_t>(index)] = true;
    ++done;
    if (progress) progress(index, o, done);
  }
  return true;
}

void collect(std::vector<Worker>& workers, std::vector<StartOutcome>& out, std::vector<bool>& seen,
             const RunProgress& progress) {
  int done = 0;
  std::size_t open = workers.size();
  while (open > 0) {
    std::vector<pollfd> fds(workers.size());
    std::transform(workers.begin(), workers.end(), fds.begin(), [](const Worker& w) { return pollfd{w.fd, POLLIN, 0}; });
    if (::poll(fds.data(), fds.size(), -1) < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("poll: ") + std::strerror(errno));
    }
    for (std::size_t k = 0; k < workers.size(); ++k) {
      if (workers[k].fd < 0 || fds[k].revents == 0) continue;
      if (!drain(workers[k], out, seen, done, progress)) {
        ::close(workers[k].fd);
        workers[k].fd = -1;
        --open;
      }
    }
  }
}

void reap(const std::vector<Worker>& workers) {
  for (const Worker& w : workers) {
    int status = 0;
    while (::waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {
    }
  }
}

}  // namespace

std::vector<StartOutcome> run_forked(const std::vector<Scenario>& scenarios, const StartTolerance& tolerance,
                                     int jobs, const RunProgress& progress) {
  std::vector<StartOutcome> out(scenarios.size());
  std::vector<bool> seen(scenarios.size(), false);
  if (scenarios.empty()) return out;
  const int workers_wanted = std::max(1, std::min(jobs, static_cast<int>(scenarios.size())));
  std::vector<Worker> workers = start_workers(scenarios, tolerance, workers_wanted);
  try {
    collect(workers, out, seen, progress);
  } catch (...) {
    for (const Worker& w : workers) {
      if (w.fd >= 0) ::close(w.fd);
      ::kill(w.pid, SIGTERM);
    }
    reap(workers);
    throw;
  }
  reap(workers);
  for (std::size_t k = 0; k < seen.size(); ++k) {
    if (!seen[k]) throw std::runtime_error("run " + std::to_string(k) + ": its worker died before reporting it");
  }
  return out;
}

}  // namespace vservo::sil
