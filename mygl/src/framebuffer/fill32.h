/* fill32.h — n copies of a 32-bit colour or depth value: the clears (clear.c, deferred_clear.c). */
#ifndef MYGL_FILL32_H
#define MYGL_FILL32_H

#include <stddef.h>
#include <stdint.h>
#include <string.h>
#include <wchar.h>

/* n copies of a 32-bit value (memset when its bytes are equal; else wmemset where wchar_t is 32 bits,
 * as on glibc, whose wmemset uses the CPU's widest stores; else a plain loop). */
static inline void fill32(uint32_t *p, uint32_t v, size_t n)
{
    if ((v & 0xffu) * 0x01010101u == v) {
        memset(p, (int)(v & 0xffu), n * 4);
        return;
    }
    if (sizeof(wchar_t) == sizeof(uint32_t)) {
        wchar_t wv;
        memcpy(&wv, &v, sizeof(wv));   /* the same 32 bits, whatever wchar_t's signedness */
        wmemset((wchar_t *)(void *)p, wv, n);
        return;
    }
    for (size_t i = 0; i < n; i++)
        p[i] = v;
}

#endif
