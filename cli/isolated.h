// Third-party readers (Gmsh's file readers and mesher, TetGen) run in a child process: when one
// of them crashes on a corrupt or hostile file, only the child dies and the caller reports a
// one-line InputError. Gmsh 4.8 and TetGen 1.5 have such crashes (docs/reliability.md); guarding
// each one found in cli/ (msh2_check.cpp) gives a clearer message, this gives the guarantee.
#pragma once
#include <cstdint>
#include <cstring>
#include <functional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "input_mesh.h"

namespace hbcli {

// Runs work(answer) in a forked child and returns the bytes it appended to `answer`. An
// exception in the child comes back as an InputError with its message; a child that dies (a
// signal, a sanitizer report, the time limit) becomes InputError(what + ": <program> crashed
// on it (<signal>)"). quiet: the child's stdout and stderr go to /dev/null (OpenCASCADE and
// TetGen print past their own quiet options). With HB_CLI_IN_PROCESS=1 in the environment,
// work runs in this process instead, not silenced: a debugger, or a fuzzer looking for the
// crashes themselves (scripts/fuzz.sh), then sees them.
std::string run_isolated(const std::string &what, const std::string &program, bool quiet,
                         const std::function<void(std::string &answer)> &work);

// Seconds a child may run before it is killed (0, the default: no limit). The fuzz targets set
// a limit so that a reader that loops forever is a bounded, reported error there.
void set_isolation_time_limit(unsigned seconds);

// A line on stderr counting the seconds while a child runs longer than 2 s (off by default;
// the tool turns it on when stderr is a terminal and --quiet is not given).
void set_isolation_heartbeat(bool on);

// How many children have died so far in this process (the fuzz targets count them).
unsigned long isolated_child_deaths();

// The child's answer: plain values and vectors of them, in the order they are read back.
class Packer {
 public:
  explicit Packer(std::string &out) : out_(out) {}
  template <class T>
  void put(const T &v) {
    static_assert(std::is_trivially_copyable<T>::value, "plain values only");
    out_.append(reinterpret_cast<const char *>(&v), sizeof v);
  }
  template <class T>
  void put(const std::vector<T> &v) {
    put(uint64_t(v.size()));
    if (!v.empty()) out_.append(reinterpret_cast<const char *>(v.data()), v.size() * sizeof(T));
  }
  void put(const std::string &s) { put(std::vector<char>(s.begin(), s.end())); }

 private:
  std::string &out_;
};

// Reads what a Packer wrote; a short answer throws InputError (a child that stopped mid-way).
class Unpacker {
 public:
  // Holds the answer itself (it is usually run_isolated's temporary); swapped in rather than
  // moved, which GCC 12 -O2 reports as maybe-uninitialized.
  explicit Unpacker(std::string in) { in_.swap(in); }
  template <class T>
  void get(T &v) {
    static_assert(std::is_trivially_copyable<T>::value, "plain values only");
    take(&v, sizeof v);
  }
  template <class T>
  void get(std::vector<T> &v) {
    uint64_t n = 0;
    get(n);
    if (n > (in_.size() - pos_) / sizeof(T)) short_answer();
    v.resize(size_t(n));
    if (n) take(v.data(), size_t(n) * sizeof(T));
  }
  void get(std::string &s) {
    std::vector<char> c;
    get(c);
    s.assign(c.begin(), c.end());
  }

 private:
  void take(void *dst, size_t n) {
    if (n > in_.size() - pos_) short_answer();
    std::memcpy(dst, in_.data() + pos_, n);
    pos_ += n;
  }
  [[noreturn]] static void short_answer() { throw InputError("a reader's child process sent a short answer"); }
  std::string in_;
  size_t pos_ = 0;
};

}  // namespace hbcli
