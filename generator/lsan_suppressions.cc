// LeakSanitizer's built-in suppressions for the programs that link GiNaC (the asan preset):
// CLN allocates once at start-up and never frees (26 bytes, inside libcln.so), which is not a
// leak of ours but would fail every generator run, at build time too. Compiled into each
// program that links underact_generator (an INTERFACE source); unused outside ASan.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libcln.so\nleak:libginac.so\n";
}

// Quiet about the suppression itself: the generator's stderr is compared in tests.
extern "C" const char* __lsan_default_options() { return "print_suppressions=0"; }
