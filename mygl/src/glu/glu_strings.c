/*
 * glu_strings.c — gluErrorString, gluGetString and gluCheckExtension as Mesa's GLU 9.0.2 answers them.
 * The strings below were read back from Debian 12's libGLU 9.0.2 (docs/glu.md): GL errors,
 * GLU errors, tessellator errors (GLU_TESS_ERROR1..6) and NURBS errors (GLU_NURBS_ERROR1..37);
 * anything else gives NULL.
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <stddef.h>
#include <string.h>

static const struct {
    GLenum code;
    const char *text;
} error_strings[] = {
    { 0, "no error" },
    { 1280, "invalid enumerant" },
    { 1281, "invalid value" },
    { 1282, "invalid operation" },
    { 1283, "stack overflow" },
    { 1284, "stack underflow" },
    { 1285, "out of memory" },
    { 1286, "invalid framebuffer operation" },
    { 32817, "table too large" },
    { 100900, "invalid enumerant" },
    { 100901, "invalid value" },
    { 100902, "out of memory" },
    { 100903, "incompatible gl version" },
    { 100904, "invalid operation" },
    { 100151, "gluTessBeginPolygon() must precede a gluTessEndPolygon()" },
    { 100152, "gluTessBeginContour() must precede a gluTessEndContour()" },
    { 100153, "gluTessEndPolygon() must follow a gluTessBeginPolygon()" },
    { 100154, "gluTessEndContour() must follow a gluTessBeginContour()" },
    { 100155, "a coordinate is too large" },
    { 100156, "need combine callback" },
    { 100251, "spline order un-supported" },
    { 100252, "too few knots" },
    { 100253, "valid knot range is empty" },
    { 100254, "decreasing knot sequence knot" },
    { 100255, "knot multiplicity greater than order of spline" },
    { 100256, "gluEndCurve() must follow gluBeginCurve()" },
    { 100257, "gluBeginCurve() must precede gluEndCurve()" },
    { 100258, "missing or extra geometric data" },
    { 100259, "can't draw piecewise linear trimming curves" },
    { 100260, "missing or extra domain data" },
    { 100261, "missing or extra domain data" },
    { 100262, "gluEndTrim() must precede gluEndSurface()" },
    { 100263, "gluBeginSurface() must precede gluEndSurface()" },
    { 100264, "curve of improper type passed as trim curve" },
    { 100265, "gluBeginSurface() must precede gluBeginTrim()" },
    { 100266, "gluEndTrim() must follow gluBeginTrim()" },
    { 100267, "gluBeginTrim() must precede gluEndTrim()" },
    { 100268, "invalid or missing trim curve" },
    { 100269, "gluBeginTrim() must precede gluPwlCurve()" },
    { 100270, "piecewise linear trimming curve referenced twice" },
    { 100271, "piecewise linear trimming curve and nurbs curve mixed" },
    { 100272, "improper usage of trim data type" },
    { 100273, "nurbs curve referenced twice" },
    { 100274, "nurbs curve and piecewise linear trimming curve mixed" },
    { 100275, "nurbs surface referenced twice" },
    { 100276, "invalid property" },
    { 100277, "gluEndSurface() must follow gluBeginSurface()" },
    { 100278, "intersecting or misoriented trim curves" },
    { 100279, "intersecting trim curves" },
    { 100280, "UNUSED" },
    { 100281, "unconnected trim curves" },
    { 100282, "unknown knot error" },
    { 100283, "negative vertex count encountered" },
    { 100284, "negative byte-stride encounteed" },
    { 100285, "unknown type descriptor" },
    { 100286, "null control point reference" },
    { 100287, "duplicate point on piecewise linear trimming curve" },

};

GLAPI const GLubyte *GLAPIENTRY gluErrorString(GLenum error)
{
    for (size_t i = 0; i < sizeof error_strings / sizeof error_strings[0]; i++)
        if (error_strings[i].code == error)
            return (const GLubyte *)error_strings[i].text;
    return NULL;
}

GLAPI const GLubyte *GLAPIENTRY gluGetString(GLenum name)
{
    if (name == GLU_VERSION)
        return (const GLubyte *)"1.3";
    if (name == GLU_EXTENSIONS)
        return (const GLubyte *)"GLU_EXT_nurbs_tessellator GLU_EXT_object_space_tess ";
    return NULL;
}

/* Words of extString are separated by single spaces (GLU tokenises on ' ' only); extName must equal
 * one word exactly. */
GLAPI GLboolean GLAPIENTRY gluCheckExtension(const GLubyte *extName, const GLubyte *extString)
{
    if (!extName || !extString)
        return GL_FALSE;
    const char *name = (const char *)extName, *p = (const char *)extString;
    const size_t len = strlen(name);
    if (len == 0)
        return GL_FALSE;
    while (*p) {
        while (*p == ' ')
            p++;
        const char *end = strchr(p, ' ');
        const size_t wl = end ? (size_t)(end - p) : strlen(p);
        if (wl == len && memcmp(p, name, len) == 0)
            return GL_TRUE;
        p += wl;
    }
    return GL_FALSE;
}
