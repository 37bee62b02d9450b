// Sanitizer builds only (VERSOR_SANITIZE): the command loads OpenImageIO's
// libraries with dlopen, so their thread-local storage is dynamic, and
// LeakSanitizer's tracking of dynamic TLS (through __tls_get_addr) records a
// bogus block for it in GCC 12's libasan: the leak check at exit then
// crashes ("Tracer caught signal 11", "DTLS ... at 0x42b8"). Not tracking
// dynamic TLS avoids the crash; the leak check itself still runs.
extern "C" const char* __asan_default_options();
extern "C" const char* __asan_default_options() { return "intercept_tls_get_addr=0"; }
