// LeakSanitizer hook (used only by the ASan build): Mesa's OSMesa keeps under 1 KB of one-off
// driver state until exit, which is not ours to free. Everything else still counts as a leak.
extern "C" const char* __lsan_default_suppressions();  // NOLINT(bugprone-reserved-identifier)
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libOSMesa.so\n";
}
