/* glut_window.c — libmyglut's core: argument parsing, the one offscreen "window" (an OSMesa context and
 * its RGBA buffer), callbacks, the deterministic main loop and glutGet.  See docs/glut.md.
 *
 * Frame schedule: frame 0 calls the reshape callback with the window size (GLUT does so before the first
 * display), reports GLUT_VISIBLE and displays.  Scripted event k (from -keys) is delivered at frame k + 1.
 * Every frame then fires the timers that are due, calls the idle callback once, calls the display
 * callback if a redisplay is posted, finishes rendering and writes the buffer as DIR/frame_NNNN.png.
 * GLUT_ELAPSED_TIME is frame * 16 ms. */
#include "glut_internal.h"

#include <GL/osmesa.h>

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>

#define MS_PER_FRAME 16
#define MAX_TIMERS 64

enum event_kind { EV_NONE, EV_KEY, EV_SPECIAL, EV_CLICK };

struct event {
    enum event_kind kind;
    int code;   /* key, special key or mouse button */
    int x, y;   /* click position, window coordinates (top left origin, as GLUT reports) */
};

struct timer {
    int due_ms;
    unsigned serial;
    void (*func)(int);
    int value;
};

static struct {
    int initialised;
    /* options */
    int frames;          /* -1: one more than the scripted events */
    const char *out_dir; /* NULL: no images are written */
    int size_w, size_h;  /* -size, 0 when not given */
    struct event *events;
    int nevents;
    /* init state */
    unsigned mode;
    int init_x, init_y, init_w, init_h;
    int on_close;
    /* the window */
    int window;          /* 0 when none */
    OSMesaContext ctx;
    unsigned char *buffer;
    int width, height;
    int depth_bits, stencil_bits, accum_bits;
    /* loop */
    int frame;
    int redisplay;
    int leave;
    int modifiers;
    int mouse_x, mouse_y;
    struct timer timers[MAX_TIMERS];
    int ntimers;
    unsigned timer_serial;
    /* callbacks */
    void (*display)(void);
    void (*reshape)(int, int);
    void (*keyboard)(unsigned char, int, int);
    void (*keyboard_up)(unsigned char, int, int);
    void (*special)(int, int, int);
    void (*special_up)(int, int, int);
    void (*mouse)(int, int, int, int);
    void (*motion)(int, int);
    void (*passive)(int, int);
    void (*entry)(int);
    void (*visibility)(int);
    void (*window_status)(int);
    void (*idle)(void);
    void (*close)(void);
} G = {
    .frames = -1,
    .init_x = -1, .init_y = -1, .init_w = 300, .init_h = 300,
    .on_close = GLUT_ACTION_EXIT,
};

static void fatal(const char *fmt, const char *arg)
{
    fprintf(stderr, "myglut: ");
    fprintf(stderr, fmt, arg);
    fputc('\n', stderr);
    exit(1);
}

/* ---------------------------------------------------------------------------------------------------
 * -keys script: one token per frame.  A token is a single character (the key), or <name>: left right up
 * down pgup pgdn home end ins f1..f12 (special keys), esc space enter tab bs del lt gt (characters), -
 * (a frame without an event), click X Y / rclick X Y / mclick X Y (button down then up at X, Y). */
static int special_by_name(const char *n)
{
    static const struct { const char *name; int key; } names[] = {
        {"left", GLUT_KEY_LEFT}, {"right", GLUT_KEY_RIGHT}, {"up", GLUT_KEY_UP}, {"down", GLUT_KEY_DOWN},
        {"pgup", GLUT_KEY_PAGE_UP}, {"pgdn", GLUT_KEY_PAGE_DOWN}, {"home", GLUT_KEY_HOME},
        {"end", GLUT_KEY_END}, {"ins", GLUT_KEY_INSERT},
    };
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
        if (strcmp(n, names[i].name) == 0)
            return names[i].key;
    if ((n[0] == 'f' || n[0] == 'F') && n[1]) {
        char *end;
        long k = strtol(n + 1, &end, 10);
        if (!*end && k >= 1 && k <= 12)
            return (int)k;
    }
    return -1;
}

static int char_by_name(const char *n)
{
    static const struct { const char *name; int c; } names[] = {
        {"esc", 27}, {"space", ' '}, {"enter", 13}, {"tab", 9}, {"bs", 8}, {"del", 127},
        {"lt", '<'}, {"gt", '>'},
    };
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
        if (strcmp(n, names[i].name) == 0)
            return names[i].c;
    return -1;
}

static void parse_keys(const char *s)
{
    size_t cap = strlen(s) + 1;
    G.events = calloc(cap, sizeof *G.events);
    G.nevents = 0;
    while (*s) {
        struct event ev = {EV_KEY, (unsigned char)*s, 0, 0};
        if (*s == '<') {
            const char *close = strchr(s, '>');
            if (!close)
                fatal("-keys: '<' without '>' in \"%s\"", s);
            char name[64];
            size_t len = (size_t)(close - s - 1);
            if (len >= sizeof name)
                fatal("-keys: token too long at \"%s\"", s);
            memcpy(name, s + 1, len);
            name[len] = 0;
            int button = -1, x, y;
            char word[16];
            if (sscanf(name, "%15s %d %d", word, &x, &y) == 3 || sscanf(name, "%15[a-z]:%d,%d", word, &x, &y) == 3) {
                if (strcmp(word, "click") == 0) button = GLUT_LEFT_BUTTON;
                else if (strcmp(word, "mclick") == 0) button = GLUT_MIDDLE_BUTTON;
                else if (strcmp(word, "rclick") == 0) button = GLUT_RIGHT_BUTTON;
            }
            int k;
            if (button >= 0) {
                ev.kind = EV_CLICK;
                ev.code = button;
                ev.x = x;
                ev.y = y;
            } else if (strcmp(name, "-") == 0) {
                ev.kind = EV_NONE;
            } else if ((k = special_by_name(name)) >= 0) {
                ev.kind = EV_SPECIAL;
                ev.code = k;
            } else if ((k = char_by_name(name)) >= 0) {
                ev.code = k;
            } else {
                fatal("-keys: unknown token <%s>", name);
            }
            s = close + 1;
        } else {
            s++;
        }
        G.events[G.nevents++] = ev;
    }
}

static int parse_int(const char *opt, const char *v)
{
    char *end;
    long n = strtol(v, &end, 10);
    if (!*v || *end || n < 0 || n > 1000000)
        fatal("bad value for %s", opt);
    return (int)n;
}

void glutInit(int *argcp, char **argv)
{
    if (G.initialised) {
        fprintf(stderr, "myglut: glutInit called twice\n");
        return;
    }
    G.initialised = 1;
    if (!argcp || !argv)
        return;
    int out = 1;
    for (int i = 1; i < *argcp; i++) {
        const char *a = argv[i];
        int has_value = i + 1 < *argcp;
        if (strcmp(a, "-frames") == 0 && has_value) {
            G.frames = parse_int(a, argv[++i]);
        } else if (strcmp(a, "-keys") == 0 && has_value) {
            parse_keys(argv[++i]);
        } else if (strcmp(a, "-out") == 0 && has_value) {
            G.out_dir = argv[++i];
        } else if (strcmp(a, "-size") == 0 && has_value) {
            const char *v = argv[++i];
            if (sscanf(v, "%dx%d", &G.size_w, &G.size_h) != 2 || G.size_w <= 0 || G.size_h <= 0 ||
                G.size_w > 8192 || G.size_h > 8192)
                fatal("-size wants WxH, not \"%s\"", v);
        } else if ((strcmp(a, "-display") == 0 || strcmp(a, "-geometry") == 0) && has_value) {
            i++; /* X11 GLUT options: accepted and ignored (there is no display) */
        } else if (strcmp(a, "-direct") == 0 || strcmp(a, "-indirect") == 0 || strcmp(a, "-iconic") == 0 ||
                   strcmp(a, "-gldebug") == 0 || strcmp(a, "-sync") == 0) {
            /* ignored likewise */
        } else {
            argv[out++] = argv[i];
        }
    }
    *argcp = out;
    argv[out] = NULL;
}

void glutInitDisplayMode(unsigned int mode) { G.mode = mode; }

void glutInitDisplayString(const char *s)
{
    unsigned mode = 0;
    if (s) {
        if (strstr(s, "double")) mode |= GLUT_DOUBLE;
        if (strstr(s, "depth")) mode |= GLUT_DEPTH;
        if (strstr(s, "stencil")) mode |= GLUT_STENCIL;
        if (strstr(s, "acc")) mode |= GLUT_ACCUM;
        if (strstr(s, "alpha")) mode |= GLUT_ALPHA;
    }
    G.mode = mode;
}

void glutInitWindowPosition(int x, int y)
{
    G.init_x = x;
    G.init_y = y;
}

void glutInitWindowSize(int width, int height)
{
    if (width > 0 && height > 0) {
        G.init_w = width;
        G.init_h = height;
    }
}

void glutSetOption(GLenum what, int value)
{
    if (what == GLUT_ACTION_ON_WINDOW_CLOSE)
        G.on_close = value;
}

/* ---------------------------------------------------------------------------------------------------
 * The window. */
static void bind_buffer(int w, int h)
{
    unsigned char *buf = calloc((size_t)w * (size_t)h, 4);
    if (!buf)
        fatal("out of memory for a %s window", "new");
    if (!OSMesaMakeCurrent(G.ctx, buf, GL_UNSIGNED_BYTE, w, h))
        fatal("OSMesaMakeCurrent failed%s", "");
    free(G.buffer);
    G.buffer = buf;
    G.width = w;
    G.height = h;
}

int glutCreateWindow(const char *title)
{
    (void)title; /* headless: no title bar */
    if (G.window) {
        fprintf(stderr, "myglut: only one window is supported; glutCreateWindow returns the existing one\n");
        return G.window;
    }
    if (G.mode & GLUT_INDEX)
        fatal("colour-index windows are not supported (%s)", "GLUT_INDEX");
    G.depth_bits = (G.mode & GLUT_DEPTH) ? 24 : 0;
    G.stencil_bits = (G.mode & GLUT_STENCIL) ? 8 : 0;
    G.accum_bits = (G.mode & GLUT_ACCUM) ? 16 : 0;
    G.ctx = OSMesaCreateContextExt(OSMESA_RGBA, G.depth_bits, G.stencil_bits, G.accum_bits, NULL);
    if (!G.ctx)
        fatal("OSMesaCreateContextExt failed%s", "");
    int w = G.size_w ? G.size_w : G.init_w;
    int h = G.size_h ? G.size_h : G.init_h;
    bind_buffer(w, h);
    G.window = 1;
    G.redisplay = 1;
    return G.window;
}

int glutCreateSubWindow(int win, int x, int y, int width, int height)
{
    (void)win; (void)x; (void)y; (void)width; (void)height;
    fprintf(stderr, "myglut: subwindows are not supported\n");
    return 0;
}

static void destroy_window(void)
{
    if (!G.window)
        return;
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(G.ctx);
    free(G.buffer);
    G.ctx = NULL;
    G.buffer = NULL;
    G.window = 0;
}

void glutDestroyWindow(int win)
{
    if (win != G.window || !G.window)
        return;
    if (G.close)
        G.close();
    destroy_window();
    G.leave = 1;
}

void glutReshapeWindow(int width, int height)
{
    if (!G.window || width <= 0 || height <= 0 || (width == G.width && height == G.height))
        return;
    bind_buffer(width, height);
    if (G.reshape)
        G.reshape(width, height);
    else
        glViewport(0, 0, width, height);
    G.redisplay = 1;
}

void glutPostRedisplay(void) { G.redisplay = 1; }
void glutPostWindowRedisplay(int win) { if (win == G.window) G.redisplay = 1; }
int glutGetWindow(void) { return G.window; }
void glutSetWindow(int win) { (void)win; }

void glutSwapBuffers(void)
{
    /* One colour buffer: the OSMesa buffer is both back and front.  Finishing makes it complete. */
    if (G.window)
        glFinish();
}

/* Headless no-ops: there is no window system to tell. */
void glutSetWindowTitle(const char *title) { (void)title; }
void glutSetIconTitle(const char *title) { (void)title; }
void glutPositionWindow(int x, int y) { (void)x; (void)y; }
void glutPopWindow(void) {}
void glutPushWindow(void) {}
void glutIconifyWindow(void) {}
void glutShowWindow(void) {}
void glutHideWindow(void) {}
void glutFullScreen(void) {}
void glutSetCursor(int cursor) { (void)cursor; }
void glutWarpPointer(int x, int y) { G.mouse_x = x; G.mouse_y = y; }
void glutEstablishOverlay(void) {}
void glutRemoveOverlay(void) {}
void glutUseLayer(GLenum layer) { (void)layer; }
void glutPostOverlayRedisplay(void) {}
void glutShowOverlay(void) {}
void glutHideOverlay(void) {}
void glutOverlayDisplayFunc(void (*func)(void)) { (void)func; }
void glutIgnoreKeyRepeat(int ignore) { (void)ignore; }
void glutSetColor(int ndx, GLfloat r, GLfloat g, GLfloat b) { (void)ndx; (void)r; (void)g; (void)b; }
GLfloat glutGetColor(int ndx, int component) { (void)ndx; (void)component; return -1.0f; }
void glutCopyColormap(int win) { (void)win; }

/* Menus: there is no pointer to open them; they are accepted and never shown. */
static int menu_count, current_menu;
int glutCreateMenu(void (*func)(int)) { (void)func; return current_menu = ++menu_count; }
void glutDestroyMenu(int menu) { (void)menu; }
int glutGetMenu(void) { return current_menu; }
void glutSetMenu(int menu) { current_menu = menu; }
void glutAddMenuEntry(const char *label, int value) { (void)label; (void)value; }
void glutAddSubMenu(const char *label, int submenu) { (void)label; (void)submenu; }
void glutChangeToMenuEntry(int item, const char *label, int value) { (void)item; (void)label; (void)value; }
void glutChangeToSubMenu(int item, const char *label, int submenu) { (void)item; (void)label; (void)submenu; }
void glutRemoveMenuItem(int item) { (void)item; }
void glutAttachMenu(int button) { (void)button; }
void glutDetachMenu(int button) { (void)button; }
void glutMenuStatusFunc(void (*func)(int, int, int)) { (void)func; }
void glutMenuStateFunc(void (*func)(int)) { (void)func; }

/* ---------------------------------------------------------------------------------------------------
 * Callbacks. */
void glutDisplayFunc(void (*func)(void)) { G.display = func; }
void glutReshapeFunc(void (*func)(int, int)) { G.reshape = func; }
void glutKeyboardFunc(void (*func)(unsigned char, int, int)) { G.keyboard = func; }
void glutKeyboardUpFunc(void (*func)(unsigned char, int, int)) { G.keyboard_up = func; }
void glutSpecialFunc(void (*func)(int, int, int)) { G.special = func; }
void glutSpecialUpFunc(void (*func)(int, int, int)) { G.special_up = func; }
void glutMouseFunc(void (*func)(int, int, int, int)) { G.mouse = func; }
void glutMotionFunc(void (*func)(int, int)) { G.motion = func; }
void glutPassiveMotionFunc(void (*func)(int, int)) { G.passive = func; }
void glutEntryFunc(void (*func)(int)) { G.entry = func; }
void glutVisibilityFunc(void (*func)(int)) { G.visibility = func; }
void glutWindowStatusFunc(void (*func)(int)) { G.window_status = func; }
void glutIdleFunc(void (*func)(void)) { G.idle = func; }
void glutCloseFunc(void (*func)(void)) { G.close = func; }

void glutTimerFunc(unsigned int millis, void (*func)(int), int value)
{
    if (!func)
        return;
    if (G.ntimers == MAX_TIMERS) {
        fprintf(stderr, "myglut: more than %d pending timers; this one is dropped\n", MAX_TIMERS);
        return;
    }
    long due = (long)G.frame * MS_PER_FRAME + (long)millis;
    G.timers[G.ntimers++] = (struct timer){due > 0x7FFFFFFF ? 0x7FFFFFFF : (int)due, G.timer_serial++, func, value};
}

/* Fires, in due order, the timers due by now that were registered before this frame's turn began. */
static void fire_timers(void)
{
    int now = G.frame * MS_PER_FRAME;
    unsigned limit = G.timer_serial;
    for (;;) {
        int best = -1;
        for (int i = 0; i < G.ntimers; i++) {
            const struct timer *t = &G.timers[i];
            if (t->due_ms > now || t->serial >= limit)
                continue;
            if (best < 0 || t->due_ms < G.timers[best].due_ms ||
                (t->due_ms == G.timers[best].due_ms && t->serial < G.timers[best].serial))
                best = i;
        }
        if (best < 0)
            return;
        struct timer t = G.timers[best];
        G.timers[best] = G.timers[--G.ntimers];
        t.func(t.value);
    }
}

/* ---------------------------------------------------------------------------------------------------
 * The loop. */
static int key_modifiers(int c)
{
    if ((c >= 'A' && c <= 'Z') || (c && strchr("~!@#$%^&*()_+{}|:\"<>?", c)))
        return GLUT_ACTIVE_SHIFT;
    if (c >= 1 && c <= 26 && c != 8 && c != 9 && c != 13)
        return GLUT_ACTIVE_CTRL;
    return 0;
}

static void deliver(const struct event *ev)
{
    switch (ev->kind) {
    case EV_NONE:
        break;
    case EV_KEY:
        G.modifiers = key_modifiers(ev->code);
        if (G.keyboard)
            G.keyboard((unsigned char)ev->code, G.mouse_x, G.mouse_y);
        if (G.keyboard_up)
            G.keyboard_up((unsigned char)ev->code, G.mouse_x, G.mouse_y);
        break;
    case EV_SPECIAL:
        G.modifiers = 0;
        if (G.special)
            G.special(ev->code, G.mouse_x, G.mouse_y);
        if (G.special_up)
            G.special_up(ev->code, G.mouse_x, G.mouse_y);
        break;
    case EV_CLICK:
        G.modifiers = 0;
        G.mouse_x = ev->x;
        G.mouse_y = ev->y;
        if (G.passive)
            G.passive(ev->x, ev->y);
        if (G.mouse) {
            G.mouse(ev->code, GLUT_DOWN, ev->x, ev->y);
            G.mouse(ev->code, GLUT_UP, ev->x, ev->y);
        }
        break;
    }
    G.modifiers = 0;
}

static void write_frame(void)
{
    if (!G.out_dir || !G.window)
        return;
    if (mkdir(G.out_dir, 0777) != 0 && errno != EEXIST)
        fatal("cannot create the -out folder %s", G.out_dir);
    char path[4096];
    snprintf(path, sizeof path, "%s/frame_%04d.png", G.out_dir, G.frame);
    if (myglut_write_png(path, G.buffer, G.width, G.height) != 0)
        fatal("cannot write %s", path);
}

static int total_frames(void)
{
    return G.frames >= 0 ? G.frames : G.nevents + 1;
}

static void run_frame(void)
{
    if (G.frame == 0) {
        if (G.reshape)
            G.reshape(G.width, G.height);
        else
            glViewport(0, 0, G.width, G.height);
        if (G.visibility)
            G.visibility(GLUT_VISIBLE);
        if (G.window_status)
            G.window_status(GLUT_FULLY_RETAINED);
        if (G.entry)
            G.entry(GLUT_ENTERED);
        G.redisplay = 1;
    } else if (G.frame - 1 < G.nevents) {
        deliver(&G.events[G.frame - 1]);
    }
    if (G.leave || !G.window)
        return;
    fire_timers();
    if (G.leave || !G.window)
        return;
    if (G.idle)
        G.idle();
    if (G.leave || !G.window)
        return;
    if (G.redisplay && G.display) {
        G.redisplay = 0;
        G.display();
    }
    if (!G.window)
        return;
    glFinish();
    write_frame();
}

void glutMainLoopEvent(void)
{
    if (!G.window)
        return;
    run_frame();
    G.frame++;
}

static void finish(void)
{
    fflush(stdout);
    if (G.on_close == GLUT_ACTION_EXIT) {
        destroy_window();
        exit(0);
    }
}

void glutMainLoop(void)
{
    if (!G.window)
        fatal("glutMainLoop called without a window%s", "");
    if (!G.display)
        fatal("no display callback registered for window %s", "1");
    G.leave = 0;
    int n = total_frames();
    while (G.frame < n && !G.leave && G.window)
        glutMainLoopEvent();
    finish();
}

void glutLeaveMainLoop(void) { G.leave = 1; }

void glutExit(void)
{
    destroy_window();
}

/* ---------------------------------------------------------------------------------------------------
 * State. */
int glutGet(GLenum type)
{
    switch (type) {
    case GLUT_WINDOW_X: return G.init_x < 0 ? 0 : G.init_x;
    case GLUT_WINDOW_Y: return G.init_y < 0 ? 0 : G.init_y;
    case GLUT_WINDOW_WIDTH: return G.window ? G.width : 0;
    case GLUT_WINDOW_HEIGHT: return G.window ? G.height : 0;
    case GLUT_WINDOW_BUFFER_SIZE: return 32;
    case GLUT_WINDOW_STENCIL_SIZE: return G.stencil_bits;
    case GLUT_WINDOW_DEPTH_SIZE: return G.depth_bits;
    case GLUT_WINDOW_RED_SIZE:
    case GLUT_WINDOW_GREEN_SIZE:
    case GLUT_WINDOW_BLUE_SIZE:
    case GLUT_WINDOW_ALPHA_SIZE: return 8;
    case GLUT_WINDOW_ACCUM_RED_SIZE:
    case GLUT_WINDOW_ACCUM_GREEN_SIZE:
    case GLUT_WINDOW_ACCUM_BLUE_SIZE:
    case GLUT_WINDOW_ACCUM_ALPHA_SIZE: return G.accum_bits;
    case GLUT_WINDOW_DOUBLEBUFFER: return (G.mode & GLUT_DOUBLE) ? 1 : 0;
    case GLUT_WINDOW_RGBA: return 1;
    case GLUT_WINDOW_PARENT:
    case GLUT_WINDOW_NUM_CHILDREN:
    case GLUT_WINDOW_COLORMAP_SIZE:
    case GLUT_WINDOW_NUM_SAMPLES:
    case GLUT_WINDOW_STEREO:
    case GLUT_WINDOW_CURSOR:
    case GLUT_WINDOW_FORMAT_ID: return 0;
    case GLUT_SCREEN_WIDTH: return G.window ? G.width : G.init_w;
    case GLUT_SCREEN_HEIGHT: return G.window ? G.height : G.init_h;
    case GLUT_SCREEN_WIDTH_MM: return 0;
    case GLUT_SCREEN_HEIGHT_MM: return 0;
    case GLUT_MENU_NUM_ITEMS: return 0;
    case GLUT_DISPLAY_MODE_POSSIBLE: return (G.mode & (GLUT_INDEX | GLUT_STEREO | GLUT_LUMINANCE)) ? 0 : 1;
    case GLUT_INIT_WINDOW_X: return G.init_x;
    case GLUT_INIT_WINDOW_Y: return G.init_y;
    case GLUT_INIT_WINDOW_WIDTH: return G.init_w;
    case GLUT_INIT_WINDOW_HEIGHT: return G.init_h;
    case GLUT_INIT_DISPLAY_MODE: return (int)G.mode;
    case GLUT_ELAPSED_TIME: return G.frame * MS_PER_FRAME;
    case GLUT_ACTION_ON_WINDOW_CLOSE: return G.on_close;
    default: return -1;
    }
}

int glutDeviceGet(GLenum type)
{
    switch (type) {
    case GLUT_HAS_KEYBOARD: return 1; /* scripted with -keys */
    case GLUT_HAS_MOUSE: return 1;    /* scripted clicks */
    case GLUT_NUM_MOUSE_BUTTONS: return 3;
    default: return 0;
    }
}

int glutLayerGet(GLenum type)
{
    return type == GLUT_LAYER_IN_USE ? GLUT_NORMAL : 0;
}

int glutGetModifiers(void) { return G.modifiers; }

int glutExtensionSupported(const char *name)
{
    const char *ext = (const char *)glGetString(GL_EXTENSIONS);
    size_t n = name ? strlen(name) : 0;
    if (!ext || !n || strchr(name, ' '))
        return 0;
    for (const char *p = ext; (p = strstr(p, name)) != NULL; p += n)
        if ((p == ext || p[-1] == ' ') && (p[n] == ' ' || p[n] == 0))
            return 1;
    return 0;
}

void glutReportErrors(void)
{
    GLenum e;
    while ((e = glGetError()) != GL_NO_ERROR)
        fprintf(stderr, "myglut: GL error 0x%04X\n", (unsigned)e);
}
