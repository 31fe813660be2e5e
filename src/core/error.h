#pragma once
// Errors of mocapnav: bad input (a file or value a user can fix) and broken invariants (bugs).

#include <stdexcept>
#include <string>

namespace mocapnav::core {

// Where a piece of input came from: a file, and 1-based line and column (0 when unknown).
struct SourceLocation {
    std::string file;
    int line = 0;
    int column = 0;

    // "file:line:col", "file:line" or "file", whichever parts are known.
    std::string ToString() const;
};

// Bad input that the user can fix. what() reads "file:line:col: message".
class InputError : public std::runtime_error {
  public:
    InputError(SourceLocation where, const std::string& message);
    // An error about a named input (a file, an option) without a position in it.
    explicit InputError(const std::string& message);

    const SourceLocation& where() const { return where_; }
    const std::string& message() const { return message_; }

  private:
    SourceLocation where_;
    std::string message_;
};

// A broken invariant inside mocapnav: a bug, reported with the code location that found it.
class InternalError : public std::logic_error {
  public:
    using std::logic_error::logic_error;
};

// The run was interrupted (Ctrl-C): raised by long loops that poll InterruptRequested().
class Interrupted : public std::runtime_error {
  public:
    Interrupted() : std::runtime_error("interrupted") {}
};

[[noreturn]] void ThrowInternal(const char* file, int line, const std::string& what);

// Installs a SIGINT/SIGTERM handler that only sets a flag; long loops poll it and throw
// Interrupted, so destructors remove temporary files on the way out.
void InstallInterruptHandler();
bool InterruptRequested();
// Throws Interrupted when an interrupt was requested.
void ThrowIfInterrupted();

}  // namespace mocapnav::core

// Marks a function whose float division by zero is meant (an infinity, as a ray's reciprocal
// direction in a slab test): the sanitizer build checks float-divide-by-zero everywhere else.
#define MOCAPNAV_MEANS_DIVISION_BY_ZERO __attribute__((no_sanitize("float-divide-by-zero")))

// Checks an invariant; on failure throws InternalError naming this source file and line.
#define MOCAPNAV_CHECK(cond, msg)                                                           \
    do {                                                                                    \
        if (!(cond)) ::mocapnav::core::ThrowInternal(__FILE__, __LINE__, std::string(msg)); \
    } while (false)
