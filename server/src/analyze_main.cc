// dob-analyze: the service's analyses offline, as a Unix filter (docs/api.md "Batch", "Errors";
// README "Install"). The man page is generated from the --help text below at build
// time (cmake/help2man.cmake), so the text keeps man's layout: section names at column 0, body at
// column 7, an option or exit code at column 7 with its description after two spaces or on the
// next lines, deeper-indented lines after a prose line printed verbatim.
//
// Conventions:
// - Standard output carries only JSON: the answer, or the RFC 9457 problem when there is none.
//   Each problem also gets ONE human line on standard error: "dob-analyze: DETAIL (at POINTER)".
// - Input is read up to one byte past the mode's limit (--max-body-bytes for one request,
//   --max-batch-bytes for a batch) and no further, whatever arrives (/dev/zero): the handler then
//   refuses it (413). The buffer is one mapping of that size, so memory never exceeds the limit.
// - Output goes straight to file descriptor 1 with write(2), and the descriptor is closed and
//   checked at the end, so a full disk (>/dev/full) or a closed pipe is never an exit 0.
// - Exit status: 0 an answer (--batch: the batch ran, even if some lines are errors), 2 invalid
//   input, an unsupported request, an unreadable FILE or bad usage, 3 a limit or the deadline,
//   1 an internal fault or a failed write.
// - --batch reports progress on standard error when it is a terminal, or with --progress: lines
//   done of the total, rate and time left, redrawn at most 4 times a second on a terminal (one
//   line a second elsewhere), and a final line. Never on standard output.
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "proto/response.h"
#include "server/problem.h"
#include "server/batch_handler.h"
#include "server/config_flags.h"
#include "server/family_handler.h"
#include "server/window_handler.h"
#include "server/handlers.h"
#include "server/version.h"

namespace {

constexpr int kExitAnswer = 0, kExitFault = 1, kExitInvalid = 2, kExitLimit = 3;

constexpr std::string_view kHelpHead = R"(NAME
       dob-analyze - exact robust-stability sets of disturbance-observer bandwidths, offline

SYNOPSIS
       dob-analyze [OPTION]... [FILE|-]
       dob-analyze --family [OPTION]... [FILE|-]
       dob-analyze --window [OPTION]... [FILE|-]
       dob-analyze --batch [OPTION]... [FILE|-]

DESCRIPTION
       Reads one POST /v1/g-lower request (JSON) from FILE, or from standard input when FILE is -
       or absent, analyses it exactly as dob-server does and prints the response JSON on standard
       output: the robustly stable set of the DOb bandwidth g0, its lower bound g_lower and the
       conditions that set each end.

       With --family the input is a POST /v1/family body: a polynomial family given directly.
       With --window it is a POST /v1/window body: a g-lower request with the bandwidth window's
       constraints (unmodelled dynamics, performance, a sensitivity peak; docs/window.md).
       With --batch it is a POST /v1/batch body: NDJSON, one g-lower request per line with an
       optional "id". One output line per request line is printed in input order as lines
       finish, on --batch-workers threads; a bad line never stops the batch, its output line
       holds the problem under "error".

       Standard output carries only JSON. When there is no answer it is the RFC 9457 problem
       object, and standard error gets one line: dob-analyze: DETAIL (at POINTER). Input is read
       only up to one byte past its limit (--max-body-bytes, with --batch --max-batch-bytes).

OPTIONS
       --pretty  indent the answer (not with --batch, whose answers are one line each)
       --family  the input is a POST /v1/family body
       --window  the input is a POST /v1/window body
       --batch   the input is NDJSON, one g-lower request per line
       --progress
              report the progress of a batch on standard error (lines done of the total, lines
              per second, time left) even when standard error is not a terminal
       --no-progress
              no progress report, also on a terminal (where it is on by default)
       -h, --help
              print this text and exit
       --version
              print the version and exit
       --     end of options: the next argument is FILE even if it starts with -

   Limits
)";

constexpr std::string_view kHelpTail = R"(
EXIT STATUS
       0      an answer; with --batch, the batch ran, even if some of its lines are errors
       1      an internal fault, or standard output could not be written
       2      invalid input, an unsupported request, a FILE that cannot be read, or bad usage
       3      a limit was exceeded (body size, degree, parameters, batch lines) or the deadline
              passed

EXAMPLES
       The dissertation's interval example (g_lower = 24.0173230361747):
              dob-analyze --pretty examples/paper-interval.json
       The window of the dissertation's §3.2.1 weight on the interval example:
              dob-analyze --window --pretty examples/window-paper.json
       A family with a free parameter, from standard input:
              echo '{"coefficients": [1, "g", 1, 1], "free": {"name": "g", "range": [0, 5]}}' | dob-analyze --family
       A batch with progress, counting the lines that failed:
              dob-analyze --batch --progress study.ndjson >results.ndjson
              grep -c '"error"' results.ndjson
       A big study on every core with GNU parallel (docs/api.md "Running a big study"):
              parallel --pipe -N 1000 --keep-order --halt now,fail=1 \
                dob-analyze --batch --batch-workers 1 - <study.ndjson >results.ndjson
)";

// The limit flags' help (server/config_flags.h, two-space indent) moved to the body's column 7.
std::string HelpText() {
  std::string text(kHelpHead);
  const std::string limits = dob::LimitFlagsHelp();
  std::size_t start = 0;
  while (start < limits.size()) {
    const std::size_t end = std::min(limits.find('\n', start), limits.size());
    text += "     ";
    text.append(limits, start, end - start);
    text += '\n';
    start = end + 1;
  }
  text += kHelpTail;
  return text;
}

// write(2) to one descriptor, so that every failure is seen (buffered streams report ENOSPC only
// at a flush nobody checks). After the first failure nothing more is written.
class FdWriter {
 public:
  explicit FdWriter(int fd) : fd_(fd) {}

  bool Write(std::string_view text) {
    while (error_ == 0 && !text.empty()) {
      const ssize_t n = ::write(fd_, text.data(), text.size());
      if (n < 0) {
        if (errno != EINTR) error_ = errno;
        continue;
      }
      text.remove_prefix(static_cast<std::size_t>(n));
    }
    return error_ == 0;
  }

  // close(2): some file systems report a failed write only here.
  bool Close() {
    if (::close(fd_) != 0 && error_ == 0) error_ = errno;
    return error_ == 0;
  }

  std::string ErrorText() const { return std::strerror(error_); }

 private:
  int fd_;
  int error_ = 0;
};

void Say(std::string_view line) {
  FdWriter err(STDERR_FILENO);
  err.Write("dob-analyze: ");
  err.Write(line);
  err.Write("\n");
}

// The human line of a problem body: "DETAIL (at POINTER)", the pointer only when there is one.
std::string ProblemLine(std::string_view problem) {
  const nlohmann::json p = nlohmann::json::parse(problem, nullptr, /*allow_exceptions=*/false);
  std::string line = "error";
  if (p.is_object()) {
    if (auto d = p.find("detail"); d != p.end() && d->is_string()) line = d->get<std::string>();
    if (auto ptr = p.find("pointer"); ptr != p.end() && ptr->is_string() && !ptr->get<std::string>().empty()) {
      line += " (at " + ptr->get<std::string>() + ")";
    }
  }
  return line;
}

// Prints a body (and a newline unless it ends with one) on stdout and closes it; a failed write
// or close is exit 1 whatever `code` was.
int Finish(FdWriter& out, std::string_view body, int code) {
  const bool newline = body.empty() || body.back() != '\n';
  if (!out.Write(body) || (newline && !out.Write("\n")) || !out.Close()) {
    Say("cannot write standard output: " + out.ErrorText());
    return kExitFault;
  }
  return code;
}

// A problem of our own (usage, unreadable input): the problem JSON on stdout, its line on stderr.
int Refuse(FdWriter& out, const dob::Status& status, int http_status, int code) {
  const std::string body = dob::EncodeProblem(status, http_status);
  Say(ProblemLine(body));
  return Finish(out, body, code);
}

int ExitCodeForReply(const dob::HttpReply& reply) {
  switch (reply.status) {
    case 200: return kExitAnswer;
    case 400: return kExitInvalid;
    case 413: case 504: return kExitLimit;
    // 422 covers both limits (3) and unsupported structures (2): the problem type tells.
    case 422: return reply.body.find("limit-exceeded") != std::string::npos ? kExitLimit : kExitInvalid;
    default: return kExitFault;
  }
}

// The input, read to its end or to `cap` bytes, whichever comes first, into one anonymous
// mapping of `cap` bytes: the kernel backs only the pages that data reaches, so a stream without
// end (/dev/zero) costs at most `cap` bytes of memory, and nothing is copied or regrown.
class Input {
 public:
  Input() = default;
  Input(const Input&) = delete;
  Input& operator=(const Input&) = delete;
  ~Input() {
    if (data_ != nullptr) ::munmap(data_, cap_);
  }

  // Returns 0, or errno on failure (EISDIR for a directory, ENOMEM when `cap` cannot be mapped).
  int Read(int fd, std::size_t cap) {
    struct stat st {};
    if (::fstat(fd, &st) != 0) return errno;
    if (S_ISDIR(st.st_mode)) return EISDIR;
    void* map = ::mmap(nullptr, cap, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
    if (map == MAP_FAILED) return errno;
    data_ = static_cast<char*>(map);
    cap_ = cap;
    while (size_ < cap_) {
      const ssize_t n = ::read(fd, data_ + size_, cap_ - size_);
      if (n == 0) break;
      if (n < 0) {
        if (errno == EINTR) continue;
        return errno;
      }
      size_ += static_cast<std::size_t>(n);
    }
    return 0;
  }

  std::string_view text() const { return {data_, size_}; }

 private:
  char* data_ = nullptr;
  std::size_t cap_ = 0, size_ = 0;
};

// Batch progress on stderr (see the file comment). On a terminal one line is redrawn in place
// ("\r", erase to the end); elsewhere each report is a line of its own. When stdout is the same
// terminal, the line is erased before each answer line and drawn again after it.
class Progress {
 public:
  using Clock = std::chrono::steady_clock;

  Progress(std::size_t total, bool terminal, bool stdout_terminal)
      : total_(total), terminal_(terminal), shared_(terminal && stdout_terminal),
        interval_(terminal ? std::chrono::milliseconds(250) : std::chrono::milliseconds(1000)), start_(Clock::now()) {
    text_ = Text(0, start_);
    last_ = start_;
    Draw();
  }

  void BeforeOutput() {
    if (shared_ && drawn_) {
      err_.Write("\r\x1b[K");
      drawn_ = false;
    }
  }

  void Done(std::size_t done) {
    const Clock::time_point now = Clock::now();
    const bool due = now - last_ >= interval_;
    if (due) {
      text_ = Text(done, now);
      last_ = now;
    }
    if (due || (terminal_ && !drawn_)) Draw();
  }

  // The final line: always printed, ending the redrawn one.
  void Finish(const dob::BatchStats& stats) {
    const double seconds = Seconds(Clock::now());
    const std::size_t done = stats.results + stats.errors;
    std::string line = "dob-analyze: " + std::to_string(done) + " lines in " + Duration(seconds) + " (" +
                       Rate(done, seconds) + "), " + std::to_string(stats.errors) +
                       (stats.errors == 1 ? " error" : " errors");
    if (stats.stopped) line += "; stopped after " + std::to_string(done) + " of " + std::to_string(total_);
    err_.Write(terminal_ ? "\r" + line + "\x1b[K\n" : line + "\n");
    drawn_ = false;
  }

  // Leaves the terminal line for a message of its own.
  void End() {
    if (terminal_ && drawn_) err_.Write("\n");
    drawn_ = false;
  }

 private:
  double Seconds(Clock::time_point now) const { return std::chrono::duration<double>(now - start_).count(); }

  static std::string Duration(double seconds) {
    const long s = std::lround(seconds);
    char buf[48];
    if (seconds < 10) {
      std::snprintf(buf, sizeof buf, "%.1f s", seconds);
    } else if (s < 60) {
      std::snprintf(buf, sizeof buf, "%ld s", s);
    } else if (s < 3600) {
      std::snprintf(buf, sizeof buf, "%ld min %02ld s", s / 60, s % 60);
    } else {
      std::snprintf(buf, sizeof buf, "%ld h %02ld min", s / 3600, (s % 3600) / 60);
    }
    return buf;
  }

  static std::string Rate(std::size_t done, double seconds) {
    char buf[48];
    const double rate = seconds > 0 ? static_cast<double>(done) / seconds : 0;
    std::snprintf(buf, sizeof buf, rate < 100 ? "%.1f lines/s" : "%.0f lines/s", rate);
    return buf;
  }

  std::string Text(std::size_t done, Clock::time_point now) const {
    std::string text = "dob-analyze: " + std::to_string(done) + "/" + std::to_string(total_) + " lines";
    if (total_ > 0) text += " (" + std::to_string(done * 100 / total_) + " %)";
    const double seconds = Seconds(now);
    if (done > 0 && seconds > 0) {
      text += ", " + Rate(done, seconds) + ", " +
              Duration(seconds * static_cast<double>(total_ - done) / static_cast<double>(done)) + " left";
    }
    return text;
  }

  void Draw() {
    err_.Write(terminal_ ? "\r" + text_ + "\x1b[K" : text_ + "\n");
    drawn_ = terminal_;
  }

  std::size_t total_;
  bool terminal_, shared_;
  std::chrono::milliseconds interval_;
  Clock::time_point start_, last_;
  std::string text_;
  bool drawn_ = false;
  FdWriter err_{STDERR_FILENO};
};

}  // namespace

int main(int argc, char** argv) {
  FdWriter out(STDOUT_FILENO);
  std::vector<std::string> args(argv + 1, argv + argc);
  // Everything after "--" is a file name; the rest are options (and at most one FILE).
  std::vector<std::string> operands;
  if (auto dashes = std::find(args.begin(), args.end(), "--"); dashes != args.end()) {
    operands.assign(dashes + 1, args.end());
    args.erase(dashes, args.end());
  }
  for (const std::string& a : args) {
    if (a == "--help" || a == "-h") return Finish(out, HelpText(), kExitAnswer);
    if (a == "--version") return Finish(out, "dob-analyze (dob-robust) " + std::string(dob::DobVersion()), kExitAnswer);
  }

  dob::ServiceConfig config;
  if (dob::Status limits = dob::ApplyLimitFlags(args, config); !limits.ok()) {
    return Refuse(out, limits, 400, kExitInvalid);
  }
  bool pretty = false, family = false, window = false, batch = false;
  std::optional<bool> progress_flag;
  for (const std::string& a : args) {
    if (a == "--pretty") {
      pretty = true;
    } else if (a == "--family") {
      family = true;
    } else if (a == "--window") {
      window = true;
    } else if (a == "--batch") {
      batch = true;
    } else if (a == "--progress" || a == "--no-progress") {
      progress_flag = a == "--progress";
    } else if (a.size() > 1 && a[0] == '-') {
      return Refuse(out, dob::InvalidArgument("unknown option \"" + a + "\" (try --help)"), 400, kExitInvalid);
    } else {
      operands.push_back(a);
    }
  }
  if (operands.size() > 1) {
    return Refuse(out,
                  dob::InvalidArgument("one FILE at most, got \"" + operands[0] + "\" and \"" + operands[1] +
                                       "\" (usage: dob-analyze [OPTION]... [FILE|-]; try --help)"),
                  400, kExitInvalid);
  }
  if (static_cast<int>(batch) + static_cast<int>(family) + static_cast<int>(window) > 1) {
    return Refuse(out, dob::InvalidArgument("--batch, --family and --window exclude each other"), 400, kExitInvalid);
  }
  if (batch && pretty) {
    return Refuse(out, dob::InvalidArgument("--pretty does not apply to --batch: each answer is one NDJSON line"), 400,
                  kExitInvalid);
  }

  // One byte past the limit is enough for the handler to see the body is too big.
  const std::size_t cap = (batch ? config.batch.max_bytes : config.decode.json.max_bytes) + 1;
  const std::string file = operands.empty() ? "-" : operands[0];
  Input input;
  int error = 0;
  if (file == "-") {
    error = input.Read(STDIN_FILENO, cap);
  } else {
    const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
    error = fd < 0 ? errno : input.Read(fd, cap);
    if (fd >= 0) ::close(fd);
  }
  if (error != 0) {
    const std::string reason = "cannot read " + (file == "-" ? "standard input" : "\"" + file + "\"") + ": " +
                               std::strerror(error);
    if (error == ENOMEM) return Refuse(out, dob::InternalError(reason), 500, kExitFault);
    return Refuse(out, dob::InvalidArgument(reason), 400, kExitInvalid);
  }
  const std::string_view body = input.text();

  if (!batch) {
    const dob::HttpReply reply = family   ? dob::HandleFamily(body, config, pretty)
                                 : window ? dob::HandleWindow(body, config, pretty)
                                          : dob::HandleGLower(body, config, pretty);
    if (reply.status != 200) Say(ProblemLine(reply.body));
    return Finish(out, reply.body, ExitCodeForReply(reply));
  }

  std::vector<dob::BatchLine> lines;
  if (std::optional<dob::HttpReply> refusal = dob::PrepareBatch(body, std::nullopt, config, lines)) {
    Say(ProblemLine(refusal->body));
    return Finish(out, refusal->body, kExitLimit);  // 413 or 422: the batch limits
  }
  std::optional<Progress> progress;
  if (progress_flag.value_or(::isatty(STDERR_FILENO) == 1)) {
    progress.emplace(lines.size(), ::isatty(STDERR_FILENO) == 1, ::isatty(STDOUT_FILENO) == 1);
  }
  std::size_t done = 0;
  std::string buffer;
  const dob::BatchStats stats = dob::RunBatch(lines, config, [&](std::string_view line) {
    buffer.assign(line);
    buffer += '\n';
    if (progress) progress->BeforeOutput();
    const bool written = out.Write(buffer);  // line by line: a pipeline sees each answer at once
    if (progress) progress->Done(++done);
    return written;
  });
  if (stats.stopped || !out.Close()) {
    if (progress) progress->End();
    Say("cannot write standard output: " + out.ErrorText());
    return kExitFault;
  }
  if (progress) progress->Finish(stats);
  return kExitAnswer;
}
