// Default run-time options of the sanitizer build (FIVELINK_SANITIZE=ON),
// read by the ASan/LSan/UBSan run-times at start-up. Environment variables
// (ASAN_OPTIONS, LSAN_OPTIONS, UBSAN_OPTIONS) still override them.
extern "C" {

// Leaks are errors (exit code 23 with a report); stacks are symbolised.
const char* __asan_default_options() { return "detect_leaks=1:abort_on_error=0:symbolize=1"; }

// Suppressions for findings inside third-party libraries only, each with its
// reason in the file.
const char* __lsan_default_options() { return "suppressions=" FIVELINK_LSAN_SUPPRESSIONS ":print_suppressions=0"; }

// Any undefined behaviour stops the program with a stack trace.
const char* __ubsan_default_options() { return "print_stacktrace=1:halt_on_error=1"; }

}
