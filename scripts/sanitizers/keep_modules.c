/* Linked into every executable of the sanitized build (scripts/sanitize.sh): dlclose does
 * nothing, so a library unloaded at exit (Mesa's GL driver, plugins) is still mapped when
 * LeakSanitizer reports, and its report names the library instead of "<unknown module>",
 * which a suppression can match. */
int dlclose(void* handle) {
  (void)handle;
  return 0;
}
