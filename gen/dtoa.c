/* dtoa.c - shortest round-trip double-to-text.
 *
 * The algorithm is Schubfach: Raffaello Giulietti, "The Schubfach way to
 * render doubles" (2020).  Written here from the paper; the names (c, q,
 * k, vb, vbl, vbr, s, t, sp10, tp10) follow its notation.  In short: a
 * finite positive double is v = c 2^q (c < 2^53).  Every real in its
 * rounding interval R = [vl, vr] (open when c is odd, because strtod
 * rounds ties to even) reads back as v.
 * With k = floor(log10(width of R)), R holds at least one multiple of 10^k
 * and at most one of 10^(k+1).  So the shortest decimal in R is that
 * multiple of 10^(k+1) when there is one, and otherwise whichever of
 * s 10^k <= v < (s + 1) 10^k lies in R, the nearer one if both do.  All
 * that needs only v / 10^k and the bounds divided by 10^k, to two fraction
 * bits plus a "was it exact" bit (round to odd), which one 64 x 128-bit
 * multiplication by a table entry g ~ 10^-k gives.
 *
 * The table and the three floor-of-logarithm formulas are in
 * dtoa_tables.h, generated (and proven exact for every double, including
 * that a 128-bit g suffices) by tools/dtoa_tables.c.  A committed table,
 * not one computed at first use: no lazy initialisation, so no locking and
 * no first-call cost, and the proof runs where the table is made.
 *
 * Choices of this implementation (not the paper's Java-oriented code):
 * no widening of the tiniest subnormals to two digits - "%.17g"-style
 * output wants 5e-324, not 4.9e-324 - and the 10^(k+1) candidate is tried
 * for every s (for s < 10 it is 0 or 10, 0 never lies in R); the smallest
 * 20000 subnormals, where this matters, are tested one by one.  The table
 * is 128 bits wide (g in [2^127, 2^128)), and the product's fraction is
 * read down to 2^-67 (see round_to_odd), so that round to odd is exact for
 * every double, as the table generator checks.
 */
#include "dtoa.h"

#include <string.h>

#include "dtoa_tables.h"

enum {
    MANT_BITS = 52,
    EXP_MASK = 0x7ff,
    EXP_BIAS = 1075, /* v = c 2^(biased exponent - 1075) */
    Q_MIN = -1074
};
#define C_MIN ((uint64_t)1 << MANT_BITS)

/* ---- 64 x 64 -> 128-bit multiplication ---- */

#if defined(__SIZEOF_INT128__) && !defined(TG_DTOA_NO_INT128)
__extension__ typedef unsigned __int128 u128;

/* a * b; returns the high 64 bits, stores the low 64 bits in *lo. */
static uint64_t mul64(uint64_t a, uint64_t b, uint64_t *lo)
{
    u128 p = (u128)a * b;
    *lo = (uint64_t)p;
    return (uint64_t)(p >> 64);
}
#else
/* a * b from four 32 x 32-bit products, for compilers without __int128. */
static uint64_t mul64(uint64_t a, uint64_t b, uint64_t *lo)
{
    uint64_t a0 = (uint32_t)a, a1 = a >> 32, b0 = (uint32_t)b, b1 = b >> 32;
    uint64_t p00 = a0 * b0, p01 = a0 * b1, p10 = a1 * b0, p11 = a1 * b1;
    uint64_t mid = (p00 >> 32) + (uint32_t)p01 + (uint32_t)p10; /* < 3 2^32 */
    *lo = mid << 32 | (uint32_t)p00;
    return p11 + (p01 >> 32) + (p10 >> 32) + (mid >> 32);
}
#endif

/* ---- exponents ---- */

/* floor(n / 2^s), shifting only non-negative numbers (>> of a negative one
 * is implementation-defined). */
static int floor_shr(int64_t n, int s)
{
    return (int)((n + ((int64_t)TG_DTOA_FLOOR_BIAS << s)) >> s) - TG_DTOA_FLOOR_BIAS;
}

/* floor(log10 2^q) */
static int flog10_pow2(int q)
{
    return floor_shr((int64_t)q * TG_DTOA_L10_MUL, TG_DTOA_L10_SHIFT);
}

/* floor(log10 (3/4 2^q)) */
static int flog10_34_pow2(int q)
{
    return floor_shr((int64_t)q * TG_DTOA_L10_MUL - TG_DTOA_L10_34_SUB,
                     TG_DTOA_L10_SHIFT);
}

/* floor(log2 10^e) */
static int flog2_pow10(int e)
{
    return floor_shr((int64_t)e * TG_DTOA_L2_MUL, TG_DTOA_L2_SHIFT);
}

/* ---- the conversion ---- */

/* Round to odd of P = g cp / 2^128 (g = {high, low}): floor(P), with bit 0
 * forced to 1 when P is not a whole number.  Callers only compare such
 * values with even numbers, and for those the comparison is then exact.
 * Here P overestimates m 2^q / 10^k (cp = m 2^h) by less than 2^-69, and
 * tools/dtoa_tables.c proves that number to be whole or at least 2^-66
 * from whole; so a fraction below 2^-67 can only be the overestimate. */
static uint64_t round_to_odd(const uint64_t g[2], uint64_t cp)
{
    uint64_t a_lo, a_hi = mul64(g[0], cp, &a_lo);
    uint64_t b_lo, b_hi = mul64(g[1], cp, &b_lo);
    uint64_t frac = a_lo + b_hi; /* fraction bits 2^-1 .. 2^-64 */
    uint64_t whole = a_hi + (frac < a_lo);
    return whole | ((frac | b_lo >> 61) != 0);
}

/* The shortest decimal f 10^*k in the rounding interval of c 2^q, c > 0,
 * the nearest of them (ties: even f) if there are two.  f may end in
 * zeros and has at most 17 digits. */
static uint64_t to_decimal(uint64_t c, int q, int *k_out)
{
    uint64_t out = c & 1; /* odd c: the interval's ends round away */
    uint64_t cb = c << 2, cbr = cb + 2, cbl;
    int k;
    if (c != C_MIN || q == Q_MIN) {
        cbl = cb - 2;
        k = flog10_pow2(q);
    } else { /* c = 2^52: the next double down is only 2^(q-1) away */
        cbl = cb - 1;
        k = flog10_34_pow2(q);
    }
    int h = q + flog2_pow10(-k) + 1; /* in [1, 4] */
    const uint64_t *g = tg_dtoa_g[-k - TG_DTOA_G_MIN];
    uint64_t vb = round_to_odd(g, cb << h);  /* 4 v / 10^k */
    uint64_t vbl = round_to_odd(g, cbl << h); /* 4 vl / 10^k */
    uint64_t vbr = round_to_odd(g, cbr << h); /* 4 vr / 10^k */
    uint64_t s = vb >> 2;                      /* floor(v / 10^k) */
    *k_out = k;

    /* A multiple of 10^(k+1) in R: at most one of these two is. */
    uint64_t sp10 = s / 10 * 10, tp10 = sp10 + 10;
    int up_in = vbl + out <= sp10 << 2;
    int wp_in = (tp10 << 2) + out <= vbr;
    if (up_in != wp_in)
        return up_in ? sp10 : tp10;

    /* Otherwise s or s + 1; at least one of them is in R. */
    uint64_t t = s + 1;
    int u_in = vbl + out <= s << 2;
    int w_in = (t << 2) + out <= vbr;
    if (u_in != w_in)
        return u_in ? s : t;
    uint64_t mid = 4 * s + 2; /* 4 (s + 1/2) */
    return vb < mid || (vb == mid && (s & 1) == 0) ? s : t;
}

/* ---- text ---- */

static const char pairs[201] =
    "0001020304050607080910111213141516171819"
    "2021222324252627282930313233343536373839"
    "4041424344454647484950515253545556575859"
    "6061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

/* Writes the two digits of x < 100 at p. */
static void put2(char *p, uint32_t x)
{
    memcpy(p, pairs + 2 * x, 2);
}

/* Writes the eight digits of x < 10^8, leading zeros included, at p. */
static void put8(char *p, uint32_t x)
{
    uint32_t hi = x / 10000, lo = x % 10000;
    put2(p, hi / 100);
    put2(p + 2, hi % 100);
    put2(p + 4, lo / 100);
    put2(p + 6, lo % 100);
}

/* Writes the digits of x, without leading zeros, so that they end just
 * before end; returns where they start. */
static char *put_u32_back(char *end, uint32_t x)
{
    while (x >= 100) {
        end -= 2;
        put2(end, x % 100);
        x /= 100;
    }
    if (x >= 10) {
        end -= 2;
        put2(end, x);
    } else {
        *--end = (char)('0' + x);
    }
    return end;
}

/* Same for a 64-bit x, eight digits at a time (32-bit divisions). */
static char *put_u64_back(char *end, uint64_t x)
{
    while (x >= 100000000) {
        end -= 8;
        put8(end, (uint32_t)(x % 100000000));
        x /= 100000000;
    }
    return put_u32_back(end, (uint32_t)x);
}

/* Writes "e-XX" / "e+XX" (at least two exponent digits) at p; returns the
 * end. */
static char *put_exponent(char *p, int e)
{
    *p++ = 'e';
    *p++ = e < 0 ? '-' : '+';
    uint32_t a = (uint32_t)(e < 0 ? -e : e);
    if (a >= 100) {
        *p++ = (char)('0' + a / 100);
        a %= 100;
    }
    put2(p, a);
    return p + 2;
}

/* Number of leading zero bits of f > 0. */
static int leading_zeros(uint64_t f)
{
#if defined(__GNUC__) || defined(__clang__)
    return __builtin_clzll(f);
#else
    int n = 0;
    while (!(f >> 63)) {
        f <<= 1;
        n++;
    }
    return n;
#endif
}

/* Number of decimal digits of f > 0.  With b = f's bit length, the count
 * is t = floor(b log10 2) or t + 1 (1233 / 4096 ~ log10 2; exact enough
 * for b <= 64); one comparison decides. */
static int count_digits(uint64_t f)
{
    static const uint64_t pow10[20] = {
        1u, 10u, 100u, 1000u, 10000u, 100000u, 1000000u, 10000000u,
        100000000u, 1000000000u, 10000000000u, 100000000000u,
        1000000000000u, 10000000000000u, 100000000000000u,
        1000000000000000u, 10000000000000000u, 100000000000000000u,
        1000000000000000000u, 10000000000000000000u};
    int t = ((64 - leading_zeros(f)) * 1233) >> 12;
    return t + (f >= pow10[t]);
}

/* Writes f 10^k (f > 0) at p; returns the end.  With f's digits without
 * trailing zeros d1..dm and e = the exponent of d1: fixed notation when
 * -5 < e < 17, otherwise d1.d2...dm e+XX.  The digits go straight to
 * their place; to make room for the '.', they are first written one byte
 * to the right and the leading ones then moved left (at most 17 bytes;
 * for mesh coordinates one). */
static char *put_f10k(char *p, uint64_t f, int k)
{
    int n = count_digits(f), e = k + n - 1;
    if (e < 0 && e > -5) { /* 0.000ddd */
        memcpy(p, "0.0000", 6);
        char *end = p + 1 - e + n;
        put_u64_back(end, f);
        while (end[-1] == '0')
            end--;
        return end;
    }
    char *end = p + 1 + n;
    put_u64_back(end, f);
    while (end[-1] == '0') /* f > 0: stops at a nonzero digit */
        end--;
    int m = (int)(end - p - 1); /* digits left */
    if (e <= -5 || e >= 17) { /* d.ddde+XX */
        p[0] = p[1];
        if (m == 1)
            return put_exponent(p + 1, e);
        p[1] = '.';
        return put_exponent(end, e);
    }
    int whole = m < e + 1 ? m : e + 1; /* digits before the point */
    for (int i = 0; i < whole; i++)
        p[i] = p[i + 1];
    if (m > e + 1) { /* ddd.ddd */
        p[e + 1] = '.';
        return end;
    }
    memset(p + m, '0', (size_t)(e + 1 - m)); /* ddd000 */
    return p + e + 1;
}

/* Writes "nan", "inf", "-inf" or "0" for the values without digits;
 * returns the length. */
static size_t put_special(char *buf, uint64_t bits)
{
    const char *s = "0";
    if ((bits >> MANT_BITS & EXP_MASK) == EXP_MASK)
        s = bits << 12 ? "nan" : bits >> 63 ? "-inf" : "inf";
    size_t n = strlen(s);
    memcpy(buf, s, n + 1);
    return n;
}

/* See dtoa.h.  Splits x into c 2^q, handles the values without digits and
 * the whole numbers below 2^53 (exact already) itself. */
size_t tg_dtoa(double x, char buf[TG_DTOA_BUF])
{
    uint64_t bits;
    memcpy(&bits, &x, sizeof bits);
    uint64_t frac = bits & (C_MIN - 1);
    int bexp = (int)(bits >> MANT_BITS & EXP_MASK);
    if (bexp == EXP_MASK || (bits << 1) == 0)
        return put_special(buf, bits);

    char *p = buf;
    if (bits >> 63)
        *p++ = '-';
    uint64_t c = bexp ? frac | C_MIN : frac;
    int q = bexp ? bexp - EXP_BIAS : Q_MIN;
    uint64_t f;
    int k = 0;
    if (q < 0 && q >= -MANT_BITS && (c & (((uint64_t)1 << -q) - 1)) == 0)
        f = c >> -q; /* a whole number below 2^53 is its own shortest form */
    else
        f = to_decimal(c, q, &k);
    p = put_f10k(p, f, k);
    *p = '\0';
    return (size_t)(p - buf);
}

/* See dtoa.h.  The digits go straight to their place, counted first: no
 * scratch copy (a memcpy of unknown length costs more than the digits). */
size_t tg_utoa(uint32_t x, char buf[16])
{
    size_t n = x ? (size_t)count_digits(x) : 1;
    put_u32_back(buf + n, x);
    buf[n] = '\0';
    return n;
}
