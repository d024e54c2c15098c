// matrix_vs_glm.cpp: mygl's matrices against GLM's, for thousands of seeded random inputs (GoogleTest).
//
// GLM (0.9.9, header-only, pure C++ path forced below, default right-handed and depth -1..1 conventions) is an
// independent implementation of the same formulas. Each case loads a base matrix B (identity, a general matrix or
// an affine one), applies one GL call and reads the result with glGetFloatv; the GLM side computes
// glm::<op>(B, ...). Float-for-float, some of the operations must agree exactly and some only closely:
//
// EXACT (compared with ==, which also equates -0 and +0):
//   glTranslatef  m[12+i] = ((m[i]*x + m[4+i]*y) + m[8+i]*z) + m[12+i]: glm::translate sums the same products in
//                 the same order.
//   glScalef      columns 0..2 multiplied in place: so does glm::scale.
//   glFrustum     the arguments arrive as floats-valued doubles, so the float cast is exact; x = 2n/(r−l),
//                 a = (r+l)/(r−l), c = −(f+n)/(f−n), d = −(2·f·n)/(f−n) are glm::frustum's expressions, and the
//                 4-term left-to-right matrix product is glm's operator*.
//   glOrtho, gluOrtho2D  same argument; Mesa (and so mygl) multiplies an affine current matrix with a 3-term
//                 product whose result differs from the 4-term one only in the sign of zeros.
//
// CLOSE (tolerance below), and why the last bits differ:
//   glRotatef vs glm::rotate
//     1. Radians: GL converts in double, (float)(angle·π/180.0), one rounding; glm::radians multiplies the float
//        angle by a float-rounded π/180: the sinf/cosf argument differs by up to ~1 ulp of the radian value
//        (|Δθ| ≤ 4.8e-7 for |angle| ≤ 360°), and sin/cos inherit that as an absolute error.
//     2. Axis: GL divides each component by sqrtf(x²+y²+z²); glm::normalize multiplies by inversesqrt = 1/sqrt,
//        one more rounding.
//     3. Entries: GL forms (1−c)·(x·y) − z·s from precomputed products; glm forms ((1−c)·x)·y − s·z and c + t·x:
//        a different association, a few ulps apart.
//     4. Sign of zero: GL multiplies with a 3-term product for affine matrices, so may give -0 where glm gives +0.
//   gluPerspective vs glm::perspective
//     GLU computes everything in double (cot = cos/sin of fovy/2·π/180) and rounds each entry once to float;
//     glm computes in float: tan of a float-rounded half angle, 1/(aspect·tan), −(f+n)/(f−n). Near fovy = 180°
//     the cotangent is ill-conditioned (relative error ≈ 2ε·r/sin 2r), so fovy is kept in [5°, 170°].
//   gluLookAt vs glm::lookAt
//     Same cross products and the same translation column −(side·eye, up·eye, −forward·eye) (GL gets it from
//     glTranslated(−eye), the same products in the same order), but GLU normalizes with a division by
//     (float)sqrt((double)|v|²) and glm with a multiplication by 1/sqrt(|v|²) in float. The up vector is kept at
//     least 15° away from the viewing direction, so the cross product does not cancel.
//
// Tolerance. For an element of B·X the error is bounded by a multiple of S = Σ_k |B_ik|·K_kj, where K bounds the
// terms that form X's entries (1 for a rotation's 3×3 block, |X_kj| for a perspective matrix, Σ|eye| for the
// look-at translation column): the standard forward error bound of a dot product. Per the list above, the
// worst case is ~20 float ulps of S (2.4e-6·S: rotation ≈ 1 ulp from radians + 2 from the axis + 3 from the entry
// + 4 from the product; perspective ≈ 17 ulps at fovy = 170°). The test requires |Δ| ≤ 1e-5·S + 1e-12
// (≈ 84 ulps, margin 4): an implementation error (wrong sign, transposition, pre- instead of post-multiplication,
// degrees used as radians, a missing normalization) produces |Δ| of the order of S itself, 10^5 times more. The
// 1e-12 absolute term only matters when S underflows. Each test prints its case count and its largest |Δ|/S;
// against the reference OSMesa + GLU the largest are 4.0 ε·S (rotate), 6.6 (perspective), 1.6 (look-at).
#define GLM_FORCE_PURE
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

namespace {

constexpr double kRel = 1e-5;
constexpr double kAbs = 1e-12;
constexpr double kFloatEps = 1.1920928955078125e-07;

using Mat = std::array<GLfloat, 16>;

struct Rng {
  uint64_t s;
  explicit Rng(uint64_t seed) : s(seed) {}
  uint64_t Next() {
    s ^= s >> 12;
    s ^= s << 25;
    s ^= s >> 27;
    return s * 0x2545F4914F6CDD1DULL;
  }
  double Unit() { return (double)(Next() >> 11) * (1.0 / 9007199254740992.0); }
  float Uniform(double lo, double hi) { return (float)(lo + (hi - lo) * Unit()); }
  unsigned Below(unsigned n) { return (unsigned)((Next() >> 32) % n); }
};

std::string Describe(const Mat& m) {
  std::ostringstream o;
  o.precision(9);
  for (int i = 0; i < 16; i++) o << (i ? "," : "") << m[i];
  return o.str();
}

// Base matrices: the identity, a general matrix, an affine one.
Mat RandomBase(Rng& rng, std::string* what) {
  Mat m = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  switch (rng.Below(3)) {
    case 0:
      *what = "identity";
      return m;
    case 1:
      for (auto& v : m) v = rng.Uniform(-2, 2);
      *what = "general";
      return m;
    default:
      for (auto& v : m) v = rng.Uniform(-2, 2);
      m[3] = m[7] = m[11] = 0.0f;
      m[15] = 1.0f;
      *what = "affine";
      return m;
  }
}

Mat Load(const Mat& base) {
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixf(base.data());
  return base;
}

Mat Current() {
  Mat m;
  m.fill(-12345.0f);
  glGetFloatv(GL_MODELVIEW_MATRIX, m.data());
  return m;
}

glm::mat4 ToGlm(const Mat& m) { return glm::make_mat4(m.data()); }

// K: per-entry magnitude of the terms that form the operation's own matrix (column-major, as GL stores it).
using Mag = std::array<double, 16>;

Mag RotationMagnitude() {
  Mag k{};
  for (int c = 0; c < 3; c++)
    for (int r = 0; r < 3; r++) k[c * 4 + r] = 1.0;
  k[15] = 1.0;
  return k;
}

Mag AbsOf(const glm::mat4& x) {
  Mag k;
  for (int c = 0; c < 4; c++)
    for (int r = 0; r < 4; r++) k[c * 4 + r] = std::fabs((double)x[c][r]);
  return k;
}

// S = |B|·K (matrix product of absolute values).
Mag Scale(const Mat& base, const Mag& k) {
  Mag s{};
  for (int c = 0; c < 4; c++)
    for (int r = 0; r < 4; r++) {
      double sum = 0;
      for (int j = 0; j < 4; j++) sum += std::fabs((double)base[j * 4 + r]) * k[c * 4 + j];
      s[c * 4 + r] = sum;
    }
  return s;
}

struct Stats {
  const char* what;
  int cases = 0;
  double worst = 0.0;  // max |Δ| / S, in float epsilons
  bool exact;
  ~Stats() {
    if (exact)
      std::printf("[glm] %-34s %6d cases, all bit-equal (== on every element)\n", what, cases);
    else
      std::printf("[glm] %-34s %6d cases, max |gl - glm| = %.2f eps*S (tolerance %.0f eps*S)\n", what, cases,
                  worst, kRel / kFloatEps);
  }
};

// Exact comparison: every element ==.
::testing::AssertionResult Exact(const Mat& gl, const glm::mat4& ref) {
  for (int c = 0; c < 4; c++)
    for (int r = 0; r < 4; r++)
      if (!(gl[c * 4 + r] == ref[c][r]))
        return ::testing::AssertionFailure() << "element m[" << c * 4 + r << "] (row " << r << ", col " << c
                                             << "): gl " << gl[c * 4 + r] << " glm " << ref[c][r];
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult Close(const Mat& gl, const glm::mat4& ref, const Mag& s, Stats* st) {
  for (int c = 0; c < 4; c++)
    for (int r = 0; r < 4; r++) {
      const int i = c * 4 + r;
      const double d = std::fabs((double)gl[i] - (double)ref[c][r]);
      if (s[i] > 0) st->worst = std::max(st->worst, d / s[i] / kFloatEps);
      if (!(d <= kRel * s[i] + kAbs))
        return ::testing::AssertionFailure() << "element m[" << i << "] (row " << r << ", col " << c << "): gl "
                                             << gl[i] << " glm " << ref[c][r] << " |diff| " << d << " > "
                                             << kRel * s[i] + kAbs << " (S = " << s[i] << ")";
    }
  return ::testing::AssertionSuccess();
}

class GLContext : public ::testing::Environment {
 public:
  void SetUp() override {
    ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    ASSERT_NE(ctx_, nullptr);
    ASSERT_TRUE(OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, 16, 16));
  }
  void TearDown() override {
    if (ctx_) OSMesaDestroyContext(ctx_);
  }

 private:
  OSMesaContext ctx_ = nullptr;
  std::vector<GLubyte> buffer_ = std::vector<GLubyte>(16 * 16 * 4);
};

TEST(MatrixVsGlm, Rotate) {
  Rng rng(0xA001);
  Stats st{"glRotatef vs glm::rotate", 0, 0.0, false};
  for (int i = 0; i < 6000; i++) {
    std::string kind;
    const Mat base = Load(RandomBase(rng, &kind));
    const float angle = rng.Uniform(-360, 360);
    glm::vec3 axis;
    if (i % 5 == 0) {  // axis-aligned, any sign and length
      axis = glm::vec3(0.0f);
      axis[rng.Below(3)] = (rng.Below(2) ? 1.0f : -1.0f) * rng.Uniform(0.1, 10);
    } else {
      do {
        axis = glm::vec3(rng.Uniform(-5, 5), rng.Uniform(-5, 5), rng.Uniform(-5, 5));
      } while (glm::length(axis) < 0.1f);
    }
    glRotatef(angle, axis.x, axis.y, axis.z);
    const Mat gl = Current();
    const glm::mat4 ref = glm::rotate(ToGlm(base), glm::radians(angle), axis);
    ASSERT_TRUE(Close(gl, ref, Scale(base, RotationMagnitude()), &st))
        << "glRotatef(" << angle << ", " << axis.x << ", " << axis.y << ", " << axis.z << ") on " << kind << " "
        << Describe(base);
    st.cases++;
  }
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST(MatrixVsGlm, Translate) {
  Rng rng(0xA002);
  Stats st{"glTranslatef vs glm::translate", 0, 0.0, true};
  for (int i = 0; i < 3000; i++) {
    std::string kind;
    const Mat base = Load(RandomBase(rng, &kind));
    const glm::vec3 t(rng.Uniform(-50, 50), rng.Uniform(-50, 50), rng.Uniform(-50, 50));
    glTranslatef(t.x, t.y, t.z);
    ASSERT_TRUE(Exact(Current(), glm::translate(ToGlm(base), t)))
        << "glTranslatef(" << t.x << ", " << t.y << ", " << t.z << ") on " << kind << " " << Describe(base);
    st.cases++;
  }
}

TEST(MatrixVsGlm, Scale) {
  Rng rng(0xA003);
  Stats st{"glScalef vs glm::scale", 0, 0.0, true};
  for (int i = 0; i < 3000; i++) {
    std::string kind;
    const Mat base = Load(RandomBase(rng, &kind));
    glm::vec3 v(rng.Uniform(-4, 4), rng.Uniform(-4, 4), rng.Uniform(-4, 4));
    if (i % 4 == 0) v = glm::vec3(v.x);  // uniform scale
    glScalef(v.x, v.y, v.z);
    ASSERT_TRUE(Exact(Current(), glm::scale(ToGlm(base), v)))
        << "glScalef(" << v.x << ", " << v.y << ", " << v.z << ") on " << kind << " " << Describe(base);
    st.cases++;
  }
}

TEST(MatrixVsGlm, Frustum) {
  Rng rng(0xA004);
  Stats st{"glFrustum vs glm::frustum", 0, 0.0, true};
  for (int i = 0; i < 3000; i++) {
    std::string kind;
    const Mat base = Load(RandomBase(rng, &kind));
    const float l = rng.Uniform(-5, -0.01), r = rng.Uniform(0.01, 5);
    const float b = rng.Uniform(-5, -0.01), t = rng.Uniform(0.01, 5);
    const float n = rng.Uniform(0.01, 10), f = n + rng.Uniform(0.1, 1000);
    glFrustum(l, r, b, t, n, f);
    ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    ASSERT_TRUE(Exact(Current(), ToGlm(base) * glm::frustum(l, r, b, t, n, f)))
        << "glFrustum(" << l << ", " << r << ", " << b << ", " << t << ", " << n << ", " << f << ") on " << kind;
    st.cases++;
  }
}

TEST(MatrixVsGlm, Ortho) {
  Rng rng(0xA005);
  Stats st{"glOrtho vs glm::ortho", 0, 0.0, true};
  for (int i = 0; i < 3000; i++) {
    std::string kind;
    const Mat base = Load(RandomBase(rng, &kind));
    float v[6];
    for (float& x : v) x = rng.Uniform(-100, 100);
    if (v[0] == v[1] || v[2] == v[3] || v[4] == v[5]) continue;
    glOrtho(v[0], v[1], v[2], v[3], v[4], v[5]);
    ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    ASSERT_TRUE(Exact(Current(), ToGlm(base) * glm::ortho(v[0], v[1], v[2], v[3], v[4], v[5])))
        << "glOrtho(" << v[0] << ", " << v[1] << ", " << v[2] << ", " << v[3] << ", " << v[4] << ", " << v[5]
        << ") on " << kind;
    st.cases++;
  }
}

TEST(MatrixVsGlm, Ortho2D) {
  Rng rng(0xA006);
  Stats st{"gluOrtho2D vs glm::ortho (4 args)", 0, 0.0, true};
  for (int i = 0; i < 2000; i++) {
    std::string kind;
    const Mat base = Load(RandomBase(rng, &kind));
    const float l = rng.Uniform(-1000, 1000), r = rng.Uniform(-1000, 1000);
    const float b = rng.Uniform(-1000, 1000), t = rng.Uniform(-1000, 1000);
    if (l == r || b == t) continue;
    gluOrtho2D(l, r, b, t);
    ASSERT_TRUE(Exact(Current(), ToGlm(base) * glm::ortho(l, r, b, t)))
        << "gluOrtho2D(" << l << ", " << r << ", " << b << ", " << t << ") on " << kind;
    st.cases++;
  }
}

TEST(MatrixVsGlm, Perspective) {
  Rng rng(0xA007);
  Stats st{"gluPerspective vs glm::perspective", 0, 0.0, false};
  for (int i = 0; i < 4000; i++) {
    std::string kind;
    const Mat base = Load(RandomBase(rng, &kind));
    const float fovy = rng.Uniform(5, 170), aspect = rng.Uniform(0.2, 5);
    const float n = rng.Uniform(0.01, 10), f = n + rng.Uniform(0.1, 1000);
    gluPerspective(fovy, aspect, n, f);
    const glm::mat4 p = glm::perspective(glm::radians(fovy), aspect, n, f);
    ASSERT_TRUE(Close(Current(), ToGlm(base) * p, Scale(base, AbsOf(p)), &st))
        << "gluPerspective(" << fovy << ", " << aspect << ", " << n << ", " << f << ") on " << kind << " "
        << Describe(base);
    st.cases++;
  }
}

TEST(MatrixVsGlm, LookAt) {
  Rng rng(0xA008);
  Stats st{"gluLookAt vs glm::lookAt", 0, 0.0, false};
  for (int i = 0; i < 4000; i++) {
    std::string kind;
    const Mat base = Load(RandomBase(rng, &kind));
    glm::vec3 eye, center, up;
    do {
      eye = glm::vec3(rng.Uniform(-10, 10), rng.Uniform(-10, 10), rng.Uniform(-10, 10));
      center = glm::vec3(rng.Uniform(-10, 10), rng.Uniform(-10, 10), rng.Uniform(-10, 10));
      up = glm::vec3(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1));
    } while (glm::length(center - eye) < 0.5f || glm::length(up) < 0.2f ||
             std::fabs(glm::dot(glm::normalize(center - eye), glm::normalize(up))) > std::cos(glm::radians(15.0f)));
    gluLookAt(eye.x, eye.y, eye.z, center.x, center.y, center.z, up.x, up.y, up.z);
    Mag k = RotationMagnitude();
    const double e1 = std::fabs(eye.x) + std::fabs(eye.y) + std::fabs(eye.z);
    k[12] = k[13] = k[14] = e1;
    ASSERT_TRUE(Close(Current(), ToGlm(base) * glm::lookAt(eye, center, up), Scale(base, k), &st))
        << "gluLookAt(eye " << eye.x << " " << eye.y << " " << eye.z << ", center " << center.x << " " << center.y
        << " " << center.z << ", up " << up.x << " " << up.y << " " << up.z << ") on " << kind;
    st.cases++;
  }
}

TEST(MatrixVsGlm, ChainOfCallsMatchesTheProductOfGlmMatrices) {
  // T·R·S·P chains, post-multiplied in call order on both sides.
  Rng rng(0xA009);
  Stats st{"chains T*R*S*(frustum|ortho)", 0, 0.0, false};
  for (int i = 0; i < 2000; i++) {
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    const glm::vec3 t(rng.Uniform(-5, 5), rng.Uniform(-5, 5), rng.Uniform(-5, 5));
    const float angle = rng.Uniform(-180, 180);
    const glm::vec3 axis(rng.Uniform(0.2, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1));
    const glm::vec3 s(rng.Uniform(0.5, 2), rng.Uniform(0.5, 2), rng.Uniform(0.5, 2));
    glTranslatef(t.x, t.y, t.z);
    glRotatef(angle, axis.x, axis.y, axis.z);
    glScalef(s.x, s.y, s.z);
    const bool persp = rng.Below(2) != 0;
    if (persp)
      glFrustum(-1, 1, -0.75, 0.75, 1, 50);
    else
      glOrtho(-4, 4, -3, 3, -10, 10);
    glm::mat4 ref = glm::translate(glm::mat4(1.0f), t);
    ref = glm::rotate(ref, glm::radians(angle), axis);
    ref = glm::scale(ref, s);
    const glm::mat4 proj = persp ? glm::frustum(-1.0f, 1.0f, -0.75f, 0.75f, 1.0f, 50.0f)
                                 : glm::ortho(-4.0f, 4.0f, -3.0f, 3.0f, -10.0f, 10.0f);
    ref = ref * proj;
    // Magnitude: |T|·K_R·|S|·|P|, with the translation's own entries and the rotation bound.
    Mat tr = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, t.x, t.y, t.z, 1};
    Mag k = RotationMagnitude();
    for (int c = 0; c < 3; c++)
      for (int r = 0; r < 3; r++) k[c * 4 + r] *= std::fabs(s[c]);
    const Mag ap = AbsOf(proj);
    Mag kp{};
    for (int c = 0; c < 4; c++)
      for (int r = 0; r < 4; r++)
        for (int j = 0; j < 4; j++) kp[c * 4 + r] += k[j * 4 + r] * ap[c * 4 + j];
    ASSERT_TRUE(Close(Current(), ref, Scale(tr, kp), &st)) << "chain " << i;
    st.cases++;
  }
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ::testing::AddGlobalTestEnvironment(new GLContext);
  return RUN_ALL_TESTS();
}
