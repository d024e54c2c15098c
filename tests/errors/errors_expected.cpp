// errors_expected.cpp: the GL-specified error behaviour, asserted directly (GoogleTest).
//
// errors_vs_osmesa only proves that mygl and OSMesa agree; this test proves that what they agree on is what the
// OpenGL specification (2.1 compatibility, section 2.5 "GL Errors", 2.6.1 Begin/End, 2.11.2 matrix stacks,
// 6.1 queries) requires, so an expectation wrong in both cannot hide. The same source is linked to mygl
// (CTest errors_expected) and, to prove the expectations themselves, to OSMesa (errors_expected_osmesa).
//
// Spec rules used:
//  * An erroring command has no effect except setting the error flag; if it writes through a pointer, nothing is
//    written; if it returns a value, it returns zero (GL 3.0+ wording of section 2.5).
//  * The error flag keeps the first error until glGetError reads it; later errors are dropped.
//  * Between glBegin and glEnd only vertex-attribute commands (and a few others) are legal; any other command,
//    glGetError and glGet* included, is GL_INVALID_OPERATION.
//  * Push on a full stack: GL_STACK_OVERFLOW; pop at depth 1: GL_STACK_UNDERFLOW.
//  * glFrustum: GL_INVALID_VALUE if near <= 0, far <= 0, left == right, bottom == top or near == far.
//    glOrtho: GL_INVALID_VALUE if left == right, bottom == top or near == far.
//  * Stack depths: the spec's minimum maxima are 32 / 2 / 2; mygl promises the reference's 32 / 32 / 10.
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>

#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

namespace {

using Mat = std::array<GLfloat, 16>;

constexpr GLenum kModes[3] = {GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE};
constexpr GLenum kMatrix[3] = {GL_MODELVIEW_MATRIX, GL_PROJECTION_MATRIX, GL_TEXTURE_MATRIX};
constexpr GLenum kDepth[3] = {GL_MODELVIEW_STACK_DEPTH, GL_PROJECTION_STACK_DEPTH, GL_TEXTURE_STACK_DEPTH};
constexpr GLenum kMaxDepth[3] = {GL_MAX_MODELVIEW_STACK_DEPTH, GL_MAX_PROJECTION_STACK_DEPTH,
                                 GL_MAX_TEXTURE_STACK_DEPTH};
constexpr GLint kPromisedMax[3] = {32, 32, 10};
constexpr GLint kSpecMinimumMax[3] = {32, 2, 2};
const char* const kModeName[3] = {"GL_MODELVIEW", "GL_PROJECTION", "GL_TEXTURE"};

GLint GetInt(GLenum pname) {
  GLint v = 0x5EADBEEF;
  glGetIntegerv(pname, &v);
  return v;
}

Mat GetMatrix(int stack) {
  Mat m;
  m.fill(-12345.0f);
  glGetFloatv(kMatrix[stack], m.data());
  return m;
}

bool SameBits(const Mat& a, const Mat& b) { return std::memcmp(a.data(), b.data(), sizeof(GLfloat) * 16) == 0; }

std::string Hex(GLenum e) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%x", static_cast<unsigned>(e));
  return buf;
}

Mat Identity() { return Mat{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}; }

// A matrix distinct for each level.
Mat LevelMatrix(int level) {
  Mat m = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  m[12] = static_cast<GLfloat>(level);
  m[13] = 0.5f * static_cast<GLfloat>(level);
  m[14] = -static_cast<GLfloat>(level) - 0.25f;
  return m;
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

// Every test starts with all stacks at depth 1 holding the identity, modelview current, no error pending.
class Errors : public ::testing::Test {
 protected:
  void SetUp() override {
    for (int k = 0; k < 16 && glGetError() != GL_NO_ERROR; k++) {
    }
    for (int s = 2; s >= 0; s--) {
      glMatrixMode(kModes[s]);
      for (int k = 0; k < 40 && GetInt(kDepth[s]) > 1; k++) glPopMatrix();
      glLoadIdentity();
    }
    for (int k = 0; k < 16 && glGetError() != GL_NO_ERROR; k++) {
    }
    ASSERT_EQ(GetInt(GL_MATRIX_MODE), GL_MODELVIEW);
    for (int s = 0; s < 3; s++) ASSERT_EQ(GetInt(kDepth[s]), 1) << kModeName[s];
  }
};

TEST(ErrorsFresh, FreshContextReportsNoError) {
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(Errors, MaximumStackDepths) {
  for (int s = 0; s < 3; s++) {
    EXPECT_GE(GetInt(kMaxDepth[s]), kSpecMinimumMax[s]) << kModeName[s];
    EXPECT_EQ(GetInt(kMaxDepth[s]), kPromisedMax[s]) << kModeName[s];
  }
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(Errors, OverflowOnEveryStackLeavesTheStackUnchanged) {
  for (int s = 0; s < 3; s++) {
    SCOPED_TRACE(kModeName[s]);
    glMatrixMode(kModes[s]);
    glLoadMatrixf(LevelMatrix(1).data());
    // Depth starts at 1: max - 1 pushes succeed (31 on modelview).
    for (int k = 1; k < kPromisedMax[s]; k++) {
      glPushMatrix();
      ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR)) << "push " << k;
      EXPECT_TRUE(SameBits(GetMatrix(s), LevelMatrix(k))) << "a push copies the top, push " << k;
      glLoadMatrixf(LevelMatrix(k + 1).data());
    }
    ASSERT_EQ(GetInt(kDepth[s]), kPromisedMax[s]);
    const Mat top = GetMatrix(s);
    glPushMatrix();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_STACK_OVERFLOW));
    EXPECT_EQ(GetInt(kDepth[s]), kPromisedMax[s]);
    EXPECT_TRUE(SameBits(GetMatrix(s), top));
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR)) << "reading the error clears it";
    // The top is still the current matrix: operations still apply to it.
    glTranslatef(1.0f, 0.0f, 0.0f);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    EXPECT_EQ(GetMatrix(s)[12], top[12] + 1.0f);
    // Popping walks back through the levels.
    for (int k = kPromisedMax[s] - 1; k >= 1; k--) {
      glPopMatrix();
      ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
      EXPECT_TRUE(SameBits(GetMatrix(s), LevelMatrix(k))) << "level " << k;
    }
    EXPECT_EQ(GetInt(kDepth[s]), 1);
  }
}

TEST_F(Errors, UnderflowOnEveryStackLeavesTheStackUnchanged) {
  for (int s = 0; s < 3; s++) {
    SCOPED_TRACE(kModeName[s]);
    glMatrixMode(kModes[s]);
    glLoadMatrixf(LevelMatrix(7).data());
    glPopMatrix();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_STACK_UNDERFLOW));
    EXPECT_EQ(GetInt(kDepth[s]), 1);
    EXPECT_TRUE(SameBits(GetMatrix(s), LevelMatrix(7)));
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    // Push then two pops: the second underflows.
    glPushMatrix();
    glPopMatrix();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    glPopMatrix();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_STACK_UNDERFLOW));
  }
}

TEST_F(Errors, StacksAreIndependent) {
  glMatrixMode(GL_TEXTURE);
  for (int k = 0; k < 9; k++) glPushMatrix();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  glPushMatrix();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_STACK_OVERFLOW));
  glMatrixMode(GL_MODELVIEW);
  glPushMatrix();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR)) << "a full texture stack does not affect modelview";
  EXPECT_EQ(GetInt(GL_MODELVIEW_STACK_DEPTH), 2);
  EXPECT_EQ(GetInt(GL_PROJECTION_STACK_DEPTH), 1);
  EXPECT_EQ(GetInt(GL_TEXTURE_STACK_DEPTH), 10);
}

TEST_F(Errors, MatrixModeRejectsInvalidEnums) {
  const GLenum bad[] = {0u, 0x1703u, 0x1800u /* GL_COLOR needs ARB_imaging */, GL_TEXTURE_2D, 0xFFFFFFFFu,
                        0x11700u, GL_MODELVIEW_MATRIX};
  glMatrixMode(GL_PROJECTION);
  for (GLenum e : bad) {
    SCOPED_TRACE(Hex(e));
    glMatrixMode(e);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
    EXPECT_EQ(GetInt(GL_MATRIX_MODE), GL_PROJECTION);
    glTranslatef(0.0f, 0.0f, 1.0f);  // still applies to the projection matrix
  }
  EXPECT_EQ(GetMatrix(1)[14], 7.0f);
  EXPECT_EQ(GetMatrix(0)[14], 0.0f);
}

struct ProjCase {
  const char* what;
  bool ortho;
  double v[6];
  GLenum expected;
};

TEST_F(Errors, FrustumAndOrthoValidateTheirArguments) {
  const ProjCase cases[] = {
      {"frustum near = 0", false, {-1, 1, -1, 1, 0, 10}, GL_INVALID_VALUE},
      {"frustum near < 0", false, {-1, 1, -1, 1, -1, 10}, GL_INVALID_VALUE},
      {"frustum far = 0", false, {-1, 1, -1, 1, 1, 0}, GL_INVALID_VALUE},
      {"frustum far < 0", false, {-1, 1, -1, 1, 1, -10}, GL_INVALID_VALUE},
      {"frustum near = far", false, {-1, 1, -1, 1, 2, 2}, GL_INVALID_VALUE},
      {"frustum left = right", false, {1, 1, -1, 1, 1, 10}, GL_INVALID_VALUE},
      {"frustum bottom = top", false, {-1, 1, 3, 3, 1, 10}, GL_INVALID_VALUE},
      {"frustum left > right, far < near (valid)", false, {1, -1, -1, 1, 10, 1}, GL_NO_ERROR},
      {"frustum ordinary", false, {-2, 1, -1, 3, 0.5, 100}, GL_NO_ERROR},
      {"ortho left = right", true, {2, 2, -1, 1, -1, 1}, GL_INVALID_VALUE},
      {"ortho bottom = top", true, {-1, 1, 0, 0, -1, 1}, GL_INVALID_VALUE},
      {"ortho near = far", true, {-1, 1, -1, 1, 5, 5}, GL_INVALID_VALUE},
      {"ortho near > far, negative (valid)", true, {-3, 2, -1, 4, 5, -7}, GL_NO_ERROR},
      {"ortho near = 0 (valid)", true, {0, 640, 480, 0, 0, 1}, GL_NO_ERROR},
  };
  glMatrixMode(GL_PROJECTION);
  for (const ProjCase& c : cases) {
    SCOPED_TRACE(c.what);
    glLoadIdentity();
    glTranslatef(0.5f, 0.25f, 0.125f);
    const Mat before = GetMatrix(1);
    if (c.ortho)
      glOrtho(c.v[0], c.v[1], c.v[2], c.v[3], c.v[4], c.v[5]);
    else
      glFrustum(c.v[0], c.v[1], c.v[2], c.v[3], c.v[4], c.v[5]);
    EXPECT_EQ(glGetError(), c.expected);
    if (c.expected != GL_NO_ERROR)
      EXPECT_TRUE(SameBits(GetMatrix(1), before)) << "an erroring call has no effect";
    else
      EXPECT_FALSE(SameBits(GetMatrix(1), before)) << "a valid call changes the matrix";
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  }
}

TEST_F(Errors, GluOrtho2DIsGlOrthoWithNearMinusOneFarOne) {
  glMatrixMode(GL_PROJECTION);
  gluOrtho2D(1.0, 1.0, 0.0, 1.0);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  gluOrtho2D(0.0, 1.0, 2.0, 2.0);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  EXPECT_TRUE(SameBits(GetMatrix(1), Identity()));
  gluOrtho2D(0.0, 2.0, 0.0, 4.0);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  const Mat m = GetMatrix(1);
  EXPECT_EQ(m[0], 1.0f);
  EXPECT_EQ(m[5], 0.5f);
  EXPECT_EQ(m[10], -1.0f);
  EXPECT_EQ(m[12], -1.0f);
  EXPECT_EQ(m[13], -1.0f);
  EXPECT_EQ(m[14], 0.0f);
}

TEST_F(Errors, GluPerspectiveDegenerateArgumentsAreSilentNoOps) {
  // GLU (not GL) validates: it returns without touching the matrix and without a GL error.
  const double cases[][4] = {{45, 0, 1, 10}, {45, 1, 2, 2}, {0, 1, 1, 10}};
  glMatrixMode(GL_PROJECTION);
  for (const auto& c : cases) {
    gluPerspective(c[0], c[1], c[2], c[3]);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    EXPECT_TRUE(SameBits(GetMatrix(1), Identity()));
  }
}

TEST_F(Errors, MatrixCallsBetweenBeginAndEndAreInvalidOperationsWithoutEffect) {
  const GLfloat mf[16] = {2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 5, 6, 7, 1};
  const GLdouble md[16] = {2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 5, 6, 7, 1};
  const std::vector<std::pair<const char*, std::function<void()>>> calls = {
      {"glMatrixMode", [] { glMatrixMode(GL_PROJECTION); }},
      {"glLoadIdentity", [] { glLoadIdentity(); }},
      {"glLoadMatrixf", [&] { glLoadMatrixf(mf); }},
      {"glLoadMatrixd", [&] { glLoadMatrixd(md); }},
      {"glMultMatrixf", [&] { glMultMatrixf(mf); }},
      {"glMultMatrixd", [&] { glMultMatrixd(md); }},
      {"glPushMatrix", [] { glPushMatrix(); }},
      {"glPopMatrix", [] { glPopMatrix(); }},
      {"glRotatef", [] { glRotatef(45.0f, 1.0f, 1.0f, 0.0f); }},
      {"glRotated", [] { glRotated(45.0, 1.0, 1.0, 0.0); }},
      {"glTranslatef", [] { glTranslatef(1.0f, 2.0f, 3.0f); }},
      {"glTranslated", [] { glTranslated(1.0, 2.0, 3.0); }},
      {"glScalef", [] { glScalef(2.0f, 2.0f, 2.0f); }},
      {"glScaled", [] { glScaled(2.0, 2.0, 2.0); }},
      {"glFrustum", [] { glFrustum(-1, 1, -1, 1, 1, 10); }},
      {"glOrtho", [] { glOrtho(-1, 1, -1, 1, -1, 1); }},
      {"gluPerspective", [] { gluPerspective(60.0, 1.0, 1.0, 10.0); }},
      {"gluLookAt", [] { gluLookAt(0, 0, 5, 0, 0, 0, 0, 1, 0); }},
      {"gluOrtho2D", [] { gluOrtho2D(0, 1, 0, 1); }},
  };
  for (const auto& [name, call] : calls) {
    SCOPED_TRACE(name);
    SetUp();
    glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
    glPushMatrix();
    glTranslatef(1.0f, 0.0f, 0.0f);
    const Mat before = GetMatrix(0);
    glBegin(GL_TRIANGLES);
    call();
    glEnd();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
    EXPECT_EQ(GetInt(GL_MATRIX_MODE), GL_MODELVIEW);
    EXPECT_EQ(GetInt(GL_MODELVIEW_STACK_DEPTH), 2);
    EXPECT_TRUE(SameBits(GetMatrix(0), before));
    EXPECT_TRUE(SameBits(GetMatrix(1), Identity()));
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  }
}

TEST_F(Errors, GetErrorBetweenBeginAndEndIsAnInvalidOperationReturningZero) {
  glBegin(GL_TRIANGLES);
  const GLenum inside = glGetError();
  glEnd();
  EXPECT_EQ(inside, static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));

  // It does not read (and so does not clear) a pending error.
  glMatrixMode(0x1703);
  glBegin(GL_POINTS);
  const GLenum inside2 = glGetError();
  glEnd();
  EXPECT_EQ(inside2, static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(Errors, GetBetweenBeginAndEndIsAnInvalidOperationWritingNothing) {
  Mat m;
  m.fill(-7.0f);
  glBegin(GL_LINES);
  glGetFloatv(GL_MODELVIEW_MATRIX, m.data());
  glEnd();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  for (GLfloat v : m) EXPECT_EQ(v, -7.0f);
  GLint mode = 0x5EADBEEF;
  glBegin(GL_QUADS);
  glGetIntegerv(GL_MATRIX_MODE, &mode);
  glEnd();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  EXPECT_EQ(mode, 0x5EADBEEF);
}

TEST_F(Errors, VerticesBetweenBeginAndEndAreLegal) {
  glBegin(GL_POINTS);
  glVertex3f(0.0f, 0.0f, 0.0f);
  glVertex3f(0.5f, 0.0f, 0.0f);
  glEnd();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(Errors, TheFirstErrorIsKeptUntilRead) {
  glMatrixMode(0x1703);                // GL_INVALID_ENUM
  glFrustum(-1, 1, -1, 1, 0, 1);       // GL_INVALID_VALUE, dropped
  glPopMatrix();                       // GL_STACK_UNDERFLOW, dropped
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));

  glPopMatrix();                       // GL_STACK_UNDERFLOW
  glMatrixMode(0);                     // dropped
  glOrtho(0, 0, 0, 1, 0, 1);           // dropped
  glLoadIdentity();                    // valid: does not clear the flag
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_STACK_UNDERFLOW));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));

  glEnd();                             // GL_INVALID_OPERATION
  glMatrixMode(GL_TEXTURE);
  for (int k = 0; k < 12; k++) glPushMatrix();  // overflows, dropped
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_EQ(GetInt(GL_TEXTURE_STACK_DEPTH), 10) << "a dropped error still means the call did nothing";

  glMatrixMode(0x1703);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  glFrustum(-1, 1, -1, 1, 1, 1);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE)) << "after reading, a new error is recorded";
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(Errors, EndWithoutBegin) {
  glEnd();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  glEnd();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(Errors, BeginInsideBeginIsAnInvalidOperationAndTheFirstBeginStaysOpen) {
  glBegin(GL_POINTS);
  glBegin(GL_LINES);
  glEnd();  // closes the first glBegin
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  glEnd();  // nothing open any more
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  glTranslatef(1.0f, 0.0f, 0.0f);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_EQ(GetMatrix(0)[12], 1.0f);
}

TEST_F(Errors, BeginWithAnInvalidModeIsAnInvalidEnumAndOpensNothing) {
  const GLenum bad[] = {0x000Fu, 0x0010u, 0x0020u, 0xFFFFu, 0x1700u};
  for (GLenum mode : bad) {
    SCOPED_TRACE(Hex(mode));
    SetUp();
    glBegin(mode);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
    glTranslatef(2.0f, 0.0f, 0.0f);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR)) << "not between glBegin and glEnd";
    EXPECT_EQ(GetMatrix(0)[12], 2.0f);
    glEnd();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  }
}

TEST_F(Errors, GetWithAnUnknownEnumIsAnInvalidEnumWritingNothing) {
  const GLenum bad[] = {0x1234u, 0u, 0xFFFFFFFFu, GL_MODELVIEW /* a mode, not a state name */};
  for (GLenum pname : bad) {
    SCOPED_TRACE(Hex(pname));
    GLfloat f[4] = {-3, -3, -3, -3};
    GLint i[4] = {-3, -3, -3, -3};
    GLdouble d[4] = {-3, -3, -3, -3};
    GLboolean b[4] = {0x5A, 0x5A, 0x5A, 0x5A};
    glGetFloatv(pname, f);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
    glGetIntegerv(pname, i);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
    glGetDoublev(pname, d);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
    glGetBooleanv(pname, b);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
    for (int k = 0; k < 4; k++) {
      EXPECT_EQ(f[k], -3.0f);
      EXPECT_EQ(i[k], -3);
      EXPECT_EQ(d[k], -3.0);
      EXPECT_EQ(b[k], 0x5A);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ::testing::AddGlobalTestEnvironment(new GLContext);
  return RUN_ALL_TESTS();
}
