// mygl-rotate ANGLE X Y Z — the rotation matrix of glRotatef(ANGLE, X, Y, Z), derived step by step, and
// the same matrix from mygl (glRotatef + glGetFloatv in a mygl OSMesa context), from Mesa's OSMesa (the
// helper process mygl-rotate-osmesa: Mesa exports the same gl* names as mygl, so it cannot share this
// process) and from GLM, with the bit differences of every element.  README "The rotation matrix" has the
// derivation in prose.
#include "rotate_gl.h"

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <unistd.h>

namespace {

using Mat = std::array<float, 16>;  // column-major, as glGetFloatv returns it
struct Vec { float x, y, z; };

const char kUsage[] =
    "usage: mygl-rotate ANGLE X Y Z\n"
    "\n"
    "Prints the rotation matrix of glRotatef(ANGLE, X, Y, Z) (ANGLE in degrees, axis (X, Y, Z)):\n"
    "  1. the derivation for each basis vector e_j: the normalised axis u, v_par = (v.u)u, v_perp = v - v_par,\n"
    "     w = u x v and the rotated vector v' = v_par + cos(t) v_perp + sin(t) w, which is column j of R;\n"
    "  2. the matrix from mygl (glRotatef + glGetFloatv), from Mesa's OSMesa (helper mygl-rotate-osmesa)\n"
    "     and from GLM (glm::rotate), every element also as its float bits in hex;\n"
    "  3. the bit differences (XOR of the bits, distance in ulps) of each against OSMesa.\n"
    "Exit 0 when mygl's matrix is bit-identical to OSMesa's, 1 when it is not or OSMesa cannot be run,\n"
    "2 on bad arguments.\n";

uint32_t bits(float f)
{
    uint32_t u;
    std::memcpy(&u, &f, sizeof u);
    return u;
}

long long ulps(float a, float b)
{
    auto key = [](float f) {  // monotonic integer order of floats
        int32_t i;
        std::memcpy(&i, &f, sizeof i);
        return i < 0 ? (long long)INT32_MIN - i : (long long)i;
    };
    return std::llabs(key(a) - key(b));
}

void print_vec(const char *label, Vec v) { std::printf("    %-22s = (% .9g, % .9g, % .9g)\n", label, v.x, v.y, v.z); }

// The derivation of README "The rotation matrix", evaluated in float in the order it is written.
Mat derive(float angle, float x, float y, float z)
{
    const float theta = float(double(angle) * M_PI / 180.0);
    const float c = std::cos(theta), s = std::sin(theta);
    const float len = std::sqrt(x * x + y * y + z * z);
    Mat r{};
    r[15] = 1.0f;
    std::printf("Step 1. The angle and the axis\n");
    std::printf("    theta = %g degrees = %.9g rad  (degrees * pi / 180 in double, rounded to float)\n", angle, theta);
    std::printf("    c = cos(theta) = %.9g    s = sin(theta) = %.9g\n", c, s);
    std::printf("    |(x, y, z)| = sqrt(x*x + y*y + z*z) = %.9g\n", len);
    if (len <= 1.0e-4f) {
        std::printf("    the axis is shorter than 1e-4: glRotatef leaves the matrix unchanged (identity)\n\n");
        r[0] = r[5] = r[10] = 1.0f;
        return r;
    }
    const Vec u{x / len, y / len, z / len};
    print_vec("u = (x, y, z) / |..|", u);
    std::printf("\nSteps 2-4. Each basis vector v = e_j: split it along u and across u, turn the part across u\n"
                "by theta in the plane spanned by v_perp and w = u x v, add the parts back together\n");
    const char *names[3] = {"e_x = (1, 0, 0)", "e_y = (0, 1, 0)", "e_z = (0, 0, 1)"};
    for (int j = 0; j < 3; ++j) {
        const Vec v{j == 0 ? 1.0f : 0.0f, j == 1 ? 1.0f : 0.0f, j == 2 ? 1.0f : 0.0f};
        const float dot = v.x * u.x + v.y * u.y + v.z * u.z;
        const Vec par{dot * u.x, dot * u.y, dot * u.z};
        const Vec perp{v.x - par.x, v.y - par.y, v.z - par.z};
        const Vec w{u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x};
        const Vec out{par.x + c * perp.x + s * w.x, par.y + c * perp.y + s * w.y, par.z + c * perp.z + s * w.z};
        std::printf("  v = %s\n", names[j]);
        std::printf("    %-22s = % .9g\n", "v.u", dot);
        print_vec("v_par  = (v.u) u", par);
        print_vec("v_perp = v - v_par", perp);
        print_vec("w = u x v", w);
        print_vec("v' = v_par+c v_perp+s w", out);
        std::printf("    -> column %d of R (the image of %.3s)\n", j, names[j]);
        r[j * 4 + 0] = out.x;
        r[j * 4 + 1] = out.y;
        r[j * 4 + 2] = out.z;
    }
    std::printf("\n");
    return r;
}

void print_matrix(const char *title, const Mat &m)
{
    std::printf("%s\n", title);
    for (int row = 0; row < 4; ++row) {
        std::printf("   ");
        for (int col = 0; col < 4; ++col)
            std::printf(" % .9f", m[col * 4 + row]);
        std::printf("    ");
        for (int col = 0; col < 4; ++col)
            std::printf(" %08x", unsigned(bits(m[col * 4 + row])));
        std::printf("\n");
    }
}

int print_differences(const char *name, const Mat &m, const Mat &ref)
{
    int n = 0;
    for (int i = 0; i < 16; ++i)
        n += bits(m[i]) != bits(ref[i]);
    std::printf("  %-16s vs OSMesa: %d of 16 elements differ%s\n", name, n, n ? ":" : "");
    for (int i = 0; i < 16; ++i)
        if (bits(m[i]) != bits(ref[i]))
            std::printf("      R[%d][%d]  %08x vs %08x  xor %08x  (%lld ulp)\n", i % 4, i / 4, unsigned(bits(m[i])),
                        unsigned(bits(ref[i])), unsigned(bits(m[i]) ^ bits(ref[i])), ulps(m[i], ref[i]));
    return n;
}

// Mesa's matrix from the helper process next to this executable.
std::string osmesa_matrix(char **argv, Mat &m)
{
    char self[4096];
    ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
    if (n <= 0)
        return "cannot find this executable's directory";
    self[n] = 0;
    std::string dir(self);
    dir.resize(dir.rfind('/') + 1);
    std::string cmd = "'" + dir + "mygl-rotate-osmesa'";
    for (int i = 1; i <= 4; ++i)
        cmd += std::string(" '") + argv[i] + "'";
    FILE *p = popen(cmd.c_str(), "r");
    if (!p)
        return "cannot run " + dir + "mygl-rotate-osmesa";
    int got = 0;
    unsigned u;
    while (got < 16 && std::fscanf(p, "%x", &u) == 1) {
        uint32_t b = u;
        std::memcpy(&m[size_t(got++)], &b, sizeof b);
    }
    int status = pclose(p);
    if (got != 16 || status != 0)
        return "mygl-rotate-osmesa failed (is it built next to mygl-rotate?)";
    return "";
}

bool parse_float(const char *s, float &out)
{
    char *end = nullptr;
    out = std::strtof(s, &end);
    return end != s && *end == 0 && std::isfinite(out);
}

}  // namespace

int main(int argc, char **argv)
{
    for (int i = 1; i < argc; ++i)
        if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h")) {
            std::fputs(kUsage, stdout);
            return 0;
        }
    if (argc != 5) {
        std::fprintf(stderr, "mygl-rotate: needs exactly four numbers ANGLE X Y Z, got %d argument%s (see --help)\n",
                     argc - 1, argc == 2 ? "" : "s");
        return 2;
    }
    float a[4];
    for (int i = 0; i < 4; ++i)
        if (!parse_float(argv[i + 1], a[i])) {
            std::fprintf(stderr, "mygl-rotate: '%s' is not a finite number (see --help)\n", argv[i + 1]);
            return 2;
        }
    setenv("GALLIUM_OVERRIDE_CPU_CAPS", "sse4.1", 1);

    std::printf("glRotatef(%s, %s, %s, %s)\n\n", argv[1], argv[2], argv[3], argv[4]);
    const Mat derived = derive(a[0], a[1], a[2], a[3]);
    print_matrix("Step 5. R: its columns are the rotated basis vectors (this derivation, float, in the order above)",
                 derived);

    Mat mygl{};
    if (rotate_gl_matrix(a[0], a[1], a[2], a[3], mygl.data()) != 0) {
        std::fprintf(stderr, "mygl-rotate: cannot create a mygl OSMesa context\n");
        return 1;
    }
    const glm::mat4 g = glm::rotate(glm::mat4(1.0f), glm::radians(a[0]), glm::vec3(a[1], a[2], a[3]));
    Mat glmm{};
    for (int col = 0; col < 4; ++col)
        for (int row = 0; row < 4; ++row)
            glmm[size_t(col * 4 + row)] = g[col][row];
    Mat osmesa{};
    std::string err = osmesa_matrix(argv, osmesa);

    std::printf("\nThe same matrix from three implementations (decimal, then the float bits in hex)\n");
    print_matrix("mygl (glRotatef + glGetFloatv(GL_MODELVIEW_MATRIX))", mygl);
    if (err.empty())
        print_matrix("OSMesa (Mesa 22.3 llvmpipe, via mygl-rotate-osmesa)", osmesa);
    print_matrix("GLM (glm::rotate, glm::radians in float)", glmm);

    if (!err.empty()) {
        std::fprintf(stderr, "mygl-rotate: %s\n", err.c_str());
        return 1;
    }
    std::printf("\nBit differences\n");
    int mygl_diff = print_differences("mygl", mygl, osmesa);
    print_differences("this derivation", derived, osmesa);
    print_differences("GLM", glmm, osmesa);
    std::printf("\nresult: mygl %s OSMesa\n", mygl_diff ? "DIFFERS FROM" : "is bit-identical to");
    return mygl_diff ? 1 : 0;
}
