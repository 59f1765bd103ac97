/* The importer's fmi2CallbackLogger. It is variadic in C, which stable Rust cannot define: format the
 * message here and hand it to the Rust sink whose pointer is the first field of the component
 * environment the master passed to fmi2Instantiate. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

typedef void (*railcosim_sink)(void *env, const char *instance, int status, const char *category,
                               const char *message);

/* The layout of the Rust LogContext's first field. */
typedef struct {
    railcosim_sink sink;
} railcosim_log_context;

void railcosim_fmi2_logger(void *env, const char *instance, int status, const char *category,
                           const char *format, ...) {
    char small[1024];
    char *text = small;
    char *big = NULL;
    va_list args;
    va_list again;
    int n;

    if (format == NULL) {
        format = "(no message)";
    }
    va_start(args, format);
    va_copy(again, args);
    n = vsnprintf(small, sizeof small, format, args);
    va_end(args);
    if (n < 0) {
        text = (char *)format;
    } else if ((size_t)n >= sizeof small) {
        big = (char *)malloc((size_t)n + 1);
        if (big != NULL) {
            vsnprintf(big, (size_t)n + 1, format, again);
            text = big;
        }
    }
    va_end(again);

    if (env != NULL && ((railcosim_log_context *)env)->sink != NULL) {
        ((railcosim_log_context *)env)->sink(env, instance, status, category, text);
    } else {
        fprintf(stderr, "[%s] %s: %s\n", instance ? instance : "?", category ? category : "?", text);
    }
    free(big);
}
