// rotation_geometry.cpp: the geometry of the rotation derivation (shared/seed/rotation-about-an-arbitrary-axis.md),
// checked on the matrices glRotatef produces (GoogleTest).
//
// The lecture's claims, each a test below:
//  * the columns of R are the images of the basis vectors: R·e_i = column i ("请记住本结论");
//  * v is split into v∥ = (v·u)u and v⊥ = v − v∥; v⊥ turns in the plane spanned by v⊥ and w = u × v⊥, giving
//    v' = cosθ·v + (1 − cosθ)(v·u)u + sinθ·(u × v)  (evaluated here independently, in double);
//  * the axis is fixed (R·u = u), R is a rotation (R·Rᵀ = I, det R = 1), R(θ)·R(−θ) = I;
//  * right-hand rule: looking from the tip of the axis back at the origin, positive θ turns counter-clockwise;
//    so e_x turned +90° about e_z is e_y (and cyclically about e_x and e_y).
//
// Tolerances. The matrix is float: every element is within a few float ulps of the exact rotation for the float
// angle glRotatef was given. Float epsilon is 2^-23 ≈ 1.19e-7. The implementation (like Mesa) rounds the angle in
// radians to float before sinf/cosf, and normalizes the axis in float (≤ 2 roundings per component), so an
// element's error is at most ≈ 6 ulps of 1 (7e-7) for |angle| ≤ 360°. kTol = 4e-6 (≈ 34 ulps) leaves a margin
// of five (the reference's largest error over all checks below is about 1.0e-6) while still catching any wrong sign, transposition, missing normalization or degree/radian error
// (those are errors of order 1e-1 .. 1). Vector checks scale kTol by |v|. The maximum error seen is printed.
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <vector>

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTol = 4e-6;

using Vec = std::array<double, 3>;
using Mat3 = std::array<std::array<double, 3>, 3>;  // [row][col]

// Deterministic random numbers (xorshift64*, fixed seed per test).
struct Rng {
  uint64_t s;
  explicit Rng(uint64_t seed) : s(seed) {}
  uint64_t Next() {
    s ^= s >> 12;
    s ^= s << 25;
    s ^= s >> 27;
    return s * 0x2545F4914F6CDD1DULL;
  }
  double Uniform(double lo, double hi) { return lo + (hi - lo) * (double)(Next() >> 11) * (1.0 / 9007199254740992.0); }
};

Vec Add(Vec a, Vec b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec Sub(Vec a, Vec b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec Mul(double k, Vec a) { return {k * a[0], k * a[1], k * a[2]}; }
double Dot(Vec a, Vec b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec Cross(Vec a, Vec b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
double Norm(Vec a) { return std::sqrt(Dot(a, a)); }
Vec Normalize(Vec a) { return Mul(1.0 / Norm(a), a); }
double Dist(Vec a, Vec b) { return Norm(Sub(a, b)); }
Vec Apply(const Mat3& r, Vec v) {
  return {Dot({r[0][0], r[0][1], r[0][2]}, v), Dot({r[1][0], r[1][1], r[1][2]}, v), Dot({r[2][0], r[2][1], r[2][2]}, v)};
}

// glLoadIdentity; glRotatef; glGetFloatv — the whole 4x4 float matrix, column-major.
std::array<GLfloat, 16> RotationMatrix(float angle, float x, float y, float z) {
  std::array<GLfloat, 16> m;
  m.fill(-99.0f);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glRotatef(angle, x, y, z);
  glGetFloatv(GL_MODELVIEW_MATRIX, m.data());
  return m;
}

Mat3 Upper3(const std::array<GLfloat, 16>& m) {
  Mat3 r;
  for (int row = 0; row < 3; row++)
    for (int col = 0; col < 3; col++) r[row][col] = m[col * 4 + row];
  return r;
}

Mat3 Rotation(float angle, float x, float y, float z) { return Upper3(RotationMatrix(angle, x, y, z)); }

// The lecture's decomposition, in double: v' = cosθ·v + (1 − cosθ)(v·u)u + sinθ·(u × v).
Vec Rodrigues(double degrees, Vec axis, Vec v) {
  const Vec u = Normalize(axis);
  const double t = degrees * kPi / 180.0;
  return Add(Add(Mul(std::cos(t), v), Mul((1.0 - std::cos(t)) * Dot(v, u), u)), Mul(std::sin(t), Cross(u, v)));
}

struct MaxError {
  const char* what;
  double worst = 0.0;
  int cases = 0;
  void Note(double e) {
    worst = std::max(worst, e);
    cases++;
  }
  ~MaxError() { std::printf("[geometry] %-44s %6d checks, max error %.3g (tolerance %.3g)\n", what, cases, worst, kTol); }
};

// A random axis (not too short: glRotatef leaves the matrix alone for |axis| <= 1e-4) and angle.
struct Case {
  float angle, x, y, z;
};
Case RandomCase(Rng& rng) {
  Case c;
  do {
    c.x = (float)rng.Uniform(-3, 3);
    c.y = (float)rng.Uniform(-3, 3);
    c.z = (float)rng.Uniform(-3, 3);
  } while (Norm({c.x, c.y, c.z}) < 0.05);
  c.angle = (float)rng.Uniform(-360, 360);
  return c;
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

constexpr int kCases = 4000;

TEST(RotationGeometry, TheAxisIsFixed) {
  Rng rng(0x1111);
  MaxError err{"R·u = u"};
  for (int i = 0; i < kCases; i++) {
    const Case c = RandomCase(rng);
    const Vec u = Normalize({c.x, c.y, c.z});
    const double e = Dist(Apply(Rotation(c.angle, c.x, c.y, c.z), u), u);
    err.Note(e);
    ASSERT_LE(e, kTol) << "glRotatef(" << c.angle << ", " << c.x << ", " << c.y << ", " << c.z << ")";
  }
  // A point on the axis at any distance stays put too.
  const Vec p = Mul(7.5, Normalize({1, 2, 3}));
  EXPECT_LE(Dist(Apply(Rotation(71.0f, 1, 2, 3), p), p), kTol * 7.5);
}

TEST(RotationGeometry, TheMatrixIsOrthonormalWithDeterminantOne) {
  Rng rng(0x2222);
  MaxError orth{"R·Rᵀ = I"}, det{"det R = 1"};
  for (int i = 0; i < kCases; i++) {
    const Case c = RandomCase(rng);
    const auto full = RotationMatrix(c.angle, c.x, c.y, c.z);
    const Mat3 r = Upper3(full);
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++) {
        const double rrt = r[a][0] * r[b][0] + r[a][1] * r[b][1] + r[a][2] * r[b][2];
        const double e = std::fabs(rrt - (a == b ? 1.0 : 0.0));
        orth.Note(e);
        ASSERT_LE(e, kTol) << "(R·Rᵀ)[" << a << "][" << b << "] for glRotatef(" << c.angle << ", " << c.x << ", "
                           << c.y << ", " << c.z << ")";
      }
    const double d = Dot({r[0][0], r[0][1], r[0][2]}, Cross({r[1][0], r[1][1], r[1][2]}, {r[2][0], r[2][1], r[2][2]}));
    det.Note(std::fabs(d - 1.0));
    ASSERT_LE(std::fabs(d - 1.0), kTol);
    // The rest of the 4x4 matrix is the identity's: no translation, no projective row.
    for (int k : {3, 7, 11, 12, 13, 14}) ASSERT_EQ(full[k], 0.0f) << "element " << k;
    ASSERT_EQ(full[15], 1.0f);
  }
}

TEST(RotationGeometry, RotatingBackUndoesTheRotation) {
  Rng rng(0x3333);
  MaxError err{"R(θ)·R(−θ) = I"};
  for (int i = 0; i < kCases; i++) {
    const Case c = RandomCase(rng);
    std::array<GLfloat, 16> m;
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotatef(c.angle, c.x, c.y, c.z);
    glRotatef(-c.angle, c.x, c.y, c.z);
    glGetFloatv(GL_MODELVIEW_MATRIX, m.data());
    for (int k = 0; k < 16; k++) {
      const double e = std::fabs(m[k] - (k % 5 == 0 ? 1.0 : 0.0));
      err.Note(e);
      ASSERT_LE(e, kTol) << "element " << k << " for angle " << c.angle;
    }
  }
}

TEST(RotationGeometry, ReversingTheAxisIsRotatingBackwards) {
  // R(θ, −u) = R(−θ, u) holds exactly: negating every component of the axis or the angle flips the same signs.
  Rng rng(0x4444);
  for (int i = 0; i < kCases; i++) {
    const Case c = RandomCase(rng);
    const auto a = RotationMatrix(c.angle, -c.x, -c.y, -c.z);
    const auto b = RotationMatrix(-c.angle, c.x, c.y, c.z);
    for (int k = 0; k < 16; k++) ASSERT_EQ(a[k], b[k]) << "element " << k << " angle " << c.angle;
  }
  // Axis-aligned, non-unit: only the direction counts.
  const auto z5 = RotationMatrix(45.0f, 0, 0, 5);
  const auto z1 = RotationMatrix(45.0f, 0, 0, 1);
  EXPECT_EQ(0, std::memcmp(z5.data(), z1.data(), sizeof z5));
}

TEST(RotationGeometry, ColumnIIsTheImageOfBasisVectorI) {
  // The lecture's "remember this": R·e_i is column i. Transform e_i through GL itself (glTranslatef(e_i) computes
  // M·e_i into the translation column) and compare with column i read by glGetFloatv.
  Rng rng(0x5555);
  int cases = 0;
  for (int n = 0; n < kCases / 4; n++) {
    const Case c = RandomCase(rng);
    const auto r = RotationMatrix(c.angle, c.x, c.y, c.z);
    for (int i = 0; i < 3; i++) {
      const float e[3] = {i == 0 ? 1.0f : 0.0f, i == 1 ? 1.0f : 0.0f, i == 2 ? 1.0f : 0.0f};
      std::array<GLfloat, 16> t;
      glTranslatef(e[0], e[1], e[2]);
      glGetFloatv(GL_MODELVIEW_MATRIX, t.data());
      glTranslatef(-e[0], -e[1], -e[2]);
      for (int row = 0; row < 3; row++) {
        // R(row,i)*1 + two R(row,j)*0 terms: exact (== treats -0 and +0 as equal).
        ASSERT_EQ(t[12 + row], r[i * 4 + row]) << "row " << row << " of R·e_" << i;
      }
      // And the column is what the decomposition formula gives for v = e_i.
      const Vec expect = Rodrigues(c.angle, {c.x, c.y, c.z}, {e[0], e[1], e[2]});
      ASSERT_LE(Dist({r[i * 4 + 0], r[i * 4 + 1], r[i * 4 + 2]}, expect), kTol) << "column " << i;
      cases++;
    }
  }
  std::printf("[geometry] %-44s %6d checks, exact\n", "column i = R·e_i", cases);
}

TEST(RotationGeometry, QuarterTurnsFollowTheRightHandRule) {
  // e_x → e_y about e_z, e_y → e_z about e_x, e_z → e_x about e_y. cos(90°) in float is -4.37e-8, not 0.
  struct Q {
    Vec axis, from, to;
  } quarter[] = {{{0, 0, 1}, {1, 0, 0}, {0, 1, 0}}, {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}}};
  for (const Q& q : quarter) {
    const Mat3 r = Rotation(90.0f, (float)q.axis[0], (float)q.axis[1], (float)q.axis[2]);
    EXPECT_LE(Dist(Apply(r, q.from), q.to), 1e-7);
    const Mat3 back = Rotation(-90.0f, (float)q.axis[0], (float)q.axis[1], (float)q.axis[2]);
    EXPECT_LE(Dist(Apply(back, q.to), q.from), 1e-7);
    const Mat3 half = Rotation(180.0f, (float)q.axis[0], (float)q.axis[1], (float)q.axis[2]);
    EXPECT_LE(Dist(Apply(half, q.from), Mul(-1.0, q.from)), 2e-7);
  }
  // The exact entries for glRotatef(90, 0, 0, 1): m[1] (row 1, col 0) = sin = 1, m[4] = -1.
  const auto m = RotationMatrix(90.0f, 0, 0, 1);
  EXPECT_EQ(m[1], 1.0f);
  EXPECT_EQ(m[4], -1.0f);
  EXPECT_GT(std::fabs(m[0]), 0.0f) << "cos of the float radian value of 90° is not exactly 0";
  EXPECT_LT(std::fabs(m[0]), 1e-7f);
}

TEST(RotationGeometry, PositiveAnglesTurnCounterClockwiseSeenFromTheTip) {
  // Looking from the tip of u back at the origin, with p ⊥ u and q = u × p, the plane's "x" is p and its "y" is q
  // (counter-clockwise from p to q). The rotated p must sit at angle +θ: atan2(R·p·q, R·p·p) = θ.
  Rng rng(0x6666);
  MaxError err{"seen from the tip: angle of R·p = θ"};
  const Vec axes[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, 0, 0}, {0, -1, 0}, {0, 0, -1}};
  for (int i = 0; i < kCases; i++) {
    Vec axis;
    if (i < 600) {
      axis = axes[i % 6];
    } else {
      const Case c = RandomCase(rng);
      axis = Vec{c.x, c.y, c.z};
    }
    const float angle = (float)rng.Uniform(-179.0, 179.0);
    const Vec u = Normalize(axis);
    const Vec helper = std::fabs(u[0]) < 0.9 ? Vec{1, 0, 0} : Vec{0, 1, 0};
    const Vec p = Normalize(Cross(helper, u));
    const Vec q = Cross(u, p);
    const Vec rp = Apply(Rotation(angle, (float)axis[0], (float)axis[1], (float)axis[2]), p);
    const double seen = std::atan2(Dot(rp, q), Dot(rp, p)) * 180.0 / kPi;
    const double e = std::fabs(seen - angle) * kPi / 180.0;
    err.Note(e);
    ASSERT_LE(e, kTol) << "angle " << angle << " seen as " << seen;
    if (angle > 1.0f) {
      ASSERT_GT(Dot(Cross(p, rp), u), 0.0) << "positive angle: counter-clockwise about +u";
    } else if (angle < -1.0f) {
      ASSERT_LT(Dot(Cross(p, rp), u), 0.0) << "negative angle: clockwise about +u";
    }
    ASSERT_LE(std::fabs(Dot(rp, u)), kTol) << "p stays in the plane perpendicular to u";
  }
}

TEST(RotationGeometry, TheDecompositionFormulaAgreesWithTheMatrix) {
  Rng rng(0x7777);
  MaxError err{"R·v = cosθ v + (1−cosθ)(v·u)u + sinθ u×v"};
  for (int i = 0; i < kCases * 2; i++) {
    const Case c = RandomCase(rng);
    const Vec v = {rng.Uniform(-10, 10), rng.Uniform(-10, 10), rng.Uniform(-10, 10)};
    const Vec got = Apply(Rotation(c.angle, c.x, c.y, c.z), v);
    const Vec want = Rodrigues(c.angle, {c.x, c.y, c.z}, v);
    const double e = Dist(got, want) / std::max(1.0, Norm(v));
    err.Note(e);
    ASSERT_LE(e, kTol) << "glRotatef(" << c.angle << ", " << c.x << ", " << c.y << ", " << c.z << ") on v = (" << v[0]
                       << ", " << v[1] << ", " << v[2] << ")";
    // Length is preserved and the component along the axis is unchanged.
    const Vec u = Normalize({c.x, c.y, c.z});
    ASSERT_LE(std::fabs(Norm(got) - Norm(v)) / std::max(1.0, Norm(v)), kTol);
    ASSERT_LE(std::fabs(Dot(got, u) - Dot(v, u)) / std::max(1.0, Norm(v)), kTol);
  }
}

TEST(RotationGeometry, RotationsAboutOneAxisAdd) {
  Rng rng(0x8888);
  MaxError err{"R(α)·R(β) = R(α+β)"};
  for (int i = 0; i < kCases; i++) {
    Case c = RandomCase(rng);
    const float a = (float)rng.Uniform(-180, 180), b = (float)rng.Uniform(-180, 180);
    std::array<GLfloat, 16> ab;
    glLoadIdentity();
    glRotatef(a, c.x, c.y, c.z);
    glRotatef(b, c.x, c.y, c.z);
    glGetFloatv(GL_MODELVIEW_MATRIX, ab.data());
    const Mat3 sum = Rotation(a + b, c.x, c.y, c.z);
    const Mat3 r = Upper3(ab);
    for (int row = 0; row < 3; row++)
      for (int col = 0; col < 3; col++) {
        const double e = std::fabs(r[row][col] - sum[row][col]);
        err.Note(e);
        ASSERT_LE(e, kTol);
      }
  }
  // A full turn, and two half turns, are the identity.
  const Mat3 full = Rotation(360.0f, 1, 2, 3);
  std::array<GLfloat, 16> two;
  glLoadIdentity();
  glRotatef(180.0f, 1, 2, 3);
  glRotatef(180.0f, 1, 2, 3);
  glGetFloatv(GL_MODELVIEW_MATRIX, two.data());
  const Mat3 halves = Upper3(two);
  for (int row = 0; row < 3; row++)
    for (int col = 0; col < 3; col++) {
      EXPECT_NEAR(full[row][col], row == col ? 1.0 : 0.0, kTol);
      EXPECT_NEAR(halves[row][col], row == col ? 1.0 : 0.0, kTol);
    }
}

TEST(RotationGeometry, TheLecturesClosedFormMatrix) {
  // The final matrix of the lecture, entry by entry, in double, against glRotatef.
  Rng rng(0x9999);
  MaxError err{"closed-form R_θ entries"};
  for (int i = 0; i < kCases; i++) {
    const Case c = RandomCase(rng);
    const Vec u = Normalize({c.x, c.y, c.z});
    const double t = c.angle * kPi / 180.0, cs = std::cos(t), sn = std::sin(t), k = 1.0 - cs;
    const double ux = u[0], uy = u[1], uz = u[2];
    const Mat3 want = {{{ux * ux * k + cs, ux * uy * k - uz * sn, ux * uz * k + uy * sn},
                        {ux * uy * k + uz * sn, uy * uy * k + cs, uy * uz * k - ux * sn},
                        {ux * uz * k - uy * sn, uy * uz * k + ux * sn, uz * uz * k + cs}}};
    const Mat3 r = Rotation(c.angle, c.x, c.y, c.z);
    for (int row = 0; row < 3; row++)
      for (int col = 0; col < 3; col++) {
        const double e = std::fabs(r[row][col] - want[row][col]);
        err.Note(e);
        ASSERT_LE(e, kTol) << "entry (" << row << ", " << col << ")";
      }
  }
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ::testing::AddGlobalTestEnvironment(new GLContext);
  return RUN_ALL_TESTS();
}
