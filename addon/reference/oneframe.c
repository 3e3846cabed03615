/* oneframe.c: the one-frame GLUT runtime behind oneframe.h (the parameters
 * are described there).
 *
 * Exit status: 0 frame written; 2 bad parameters or a program this runtime
 * cannot drive; 3 the program exited before its frame; 4 output failed.
 */
#include "oneframe.h"

/* `-include oneframe.h` applies to this file too: undo the renaming so the
 * wrappers reach freeglut's own functions. */
#undef glutMainLoop
#undef glutDisplayFunc
#undef glutReshapeFunc
#undef glutKeyboardFunc
#undef glutSpecialFunc
#undef glutMouseFunc
#undef glutMotionFunc
#undef glutIdleFunc
#undef glutTimerFunc
#undef glutSwapBuffers
#undef glutPostRedisplay

#include <GL/freeglut.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include "feedback_text.h"

static void (*scene_display)(void);
static void (*scene_reshape)(int, int);
static void (*scene_keyboard)(unsigned char, int, int);
static void (*scene_special)(int, int, int);
static void (*scene_mouse)(int, int, int, int);

static enum { BEFORE_FRAME, DRAWING_FRAME, FRAME_DONE } phase = BEFORE_FRAME;
static int feedback_mode;    /* the frame goes to the feedback buffer, not to pixels */
static int window_exposed;   /* freeglut has drawn the window once: it is mapped */
static int width, height;
static unsigned char *pixels; /* the frame as glReadPixels gives it: bottom row first */
static int frame_captured;

static void fail(int status, const char *format, ...)
{
    va_list args;
    fputs("oneframe: ", stderr);
    va_start(args, format);
    vfprintf(stderr, format, args);
    va_end(args);
    fputc('\n', stderr);
    _exit(status);
}

/* GLUT programs leave through exit(); one that does so before the frame (an
 * Escape handler, a failed glutInit, a main that never enters the loop) must
 * not pass for success. */
static void check_frame_written(void)
{
    if (phase != FRAME_DONE)
        fail(3, "the program exited before its frame was captured");
}

__attribute__((constructor)) static void install_exit_check(void)
{
    atexit(check_frame_written);
}

/* freeglut will not process a window's events without a display callback.
 * This one only notes that the window is on screen; the scene's display runs
 * once, when the runtime chooses. */
static void note_exposed(void)
{
    window_exposed = 1;
}

void oneframe_glutDisplayFunc(void (*callback)(void))
{
    scene_display = callback;
    glutDisplayFunc(note_exposed);
}

/* Input callbacks are only recorded, never handed to freeglut, so nothing the
 * X server does can reach the scene: it sees exactly the replayed events. */
void oneframe_glutReshapeFunc(void (*callback)(int, int)) { scene_reshape = callback; }
void oneframe_glutKeyboardFunc(void (*callback)(unsigned char, int, int)) { scene_keyboard = callback; }
void oneframe_glutSpecialFunc(void (*callback)(int, int, int)) { scene_special = callback; }
void oneframe_glutMouseFunc(void (*callback)(int, int, int, int)) { scene_mouse = callback; }

/* One frame means no dragging and no time passing: these never fire. */
void oneframe_glutMotionFunc(void (*callback)(int, int)) { (void) callback; }
void oneframe_glutIdleFunc(void (*callback)(void)) { (void) callback; }
void oneframe_glutTimerFunc(unsigned int msecs, void (*callback)(int), int value)
{
    (void) msecs; (void) callback; (void) value;
}

/* display() runs exactly once whatever the scene asks for. */
void oneframe_glutPostRedisplay(void) {}

/* The frame as the screen shows it: the program's pixel storage and pixel transfer
 * (scales, biases, colour maps), which glReadPixels would apply, are set aside. */
static void capture(GLenum buffer)
{
    glFinish();
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    glPushAttrib(GL_PIXEL_MODE_BIT);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
    glPixelTransferf(GL_RED_SCALE, 1.0f);
    glPixelTransferf(GL_GREEN_SCALE, 1.0f);
    glPixelTransferf(GL_BLUE_SCALE, 1.0f);
    glPixelTransferf(GL_ALPHA_SCALE, 1.0f);
    glPixelTransferf(GL_RED_BIAS, 0.0f);
    glPixelTransferf(GL_GREEN_BIAS, 0.0f);
    glPixelTransferf(GL_BLUE_BIAS, 0.0f);
    glPixelTransferf(GL_ALPHA_BIAS, 0.0f);
    glReadBuffer(buffer);
    glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, pixels);
    glPopAttrib();
    glPopClientAttrib();
    frame_captured = 1;
}

/* A double-buffered frame is read from the back buffer just before it would
 * be shown; after the frame the program exits, so no swap is needed. */
void oneframe_glutSwapBuffers(void)
{
    if (phase != DRAWING_FRAME)
        glutSwapBuffers();
    else if (!feedback_mode)
        capture(GL_BACK);
}

/* ---- requested input ---------------------------------------------------- */

struct key_event {
    int special;  /* 1: special callback with a GLUT_KEY_* code; 0: keyboard() */
    int code;
};

struct named_key {
    const char *name;
    int special;
    int code;
};

static const struct named_key NAMED_KEYS[] = {
    {"F1", 1, GLUT_KEY_F1}, {"F2", 1, GLUT_KEY_F2}, {"F3", 1, GLUT_KEY_F3},
    {"F4", 1, GLUT_KEY_F4}, {"F5", 1, GLUT_KEY_F5}, {"F6", 1, GLUT_KEY_F6},
    {"F7", 1, GLUT_KEY_F7}, {"F8", 1, GLUT_KEY_F8}, {"F9", 1, GLUT_KEY_F9},
    {"F10", 1, GLUT_KEY_F10}, {"F11", 1, GLUT_KEY_F11}, {"F12", 1, GLUT_KEY_F12},
    {"LEFT", 1, GLUT_KEY_LEFT}, {"UP", 1, GLUT_KEY_UP},
    {"RIGHT", 1, GLUT_KEY_RIGHT}, {"DOWN", 1, GLUT_KEY_DOWN},
    {"PAGE_UP", 1, GLUT_KEY_PAGE_UP}, {"PAGE_DOWN", 1, GLUT_KEY_PAGE_DOWN},
    {"HOME", 1, GLUT_KEY_HOME}, {"END", 1, GLUT_KEY_END}, {"INSERT", 1, GLUT_KEY_INSERT},
    /* What freeglut's keyboard callback receives for these keys under X11. */
    {"ESC", 0, 27}, {"ENTER", 0, '\r'}, {"TAB", 0, '\t'},
    {"BACKSPACE", 0, '\b'}, {"DELETE", 0, 127}, {"LT", 0, '<'},
};

/* Parses LEGACYGL_KEYS into events; returns how many (at most strlen(keys)). */
static int parse_keys(const char *keys, struct key_event *events)
{
    int count = 0;
    while (*keys) {
        if (*keys != '<') {
            events[count].special = 0;
            events[count++].code = (unsigned char) *keys++;
            continue;
        }
        const char *end = strchr(keys, '>');
        if (!end)
            fail(2, "LEGACYGL_KEYS: '<' without a closing '>' in \"%s\" (write <LT> for '<')", keys);
        size_t length = (size_t) (end - keys - 1);
        size_t i, known = sizeof NAMED_KEYS / sizeof NAMED_KEYS[0];
        for (i = 0; i < known; i++)
            if (strlen(NAMED_KEYS[i].name) == length && strncmp(NAMED_KEYS[i].name, keys + 1, length) == 0)
                break;
        if (i == known)
            fail(2, "LEGACYGL_KEYS: unknown key name <%.*s>", (int) length, keys + 1);
        events[count].special = NAMED_KEYS[i].special;
        events[count++].code = NAMED_KEYS[i].code;
        keys = end + 1;
    }
    return count;
}

static int parse_clicks(const char *text)
{
    char *end;
    long clicks = strtol(text, &end, 10);
    if (*text == '\0' || *end != '\0' || clicks < 0 || clicks > 100000)
        fail(2, "LEGACYGL_CLICKS must be a count of clicks, not \"%s\"", text);
    return (int) clicks;
}

/* ---- output ------------------------------------------------------------- */

static void write_ppm(const char *path)
{
    FILE *out = fopen(path, "wb");
    if (!out)
        fail(4, "cannot write %s", path);
    fprintf(out, "P6\n%d %d\n255\n", width, height);
    for (int row = height - 1; row >= 0; row--)  /* PPM is top row first */
        fwrite(pixels + (size_t) row * width * 3, 3, (size_t) width, out);
    if (ferror(out) | fclose(out))
        fail(4, "failed writing %s", path);
}

static void draw_image(const char *path)
{
    pixels = malloc((size_t) width * height * 3);
    if (!pixels)
        fail(4, "out of memory for a %dx%d frame", width, height);
    scene_display();
    if (!frame_captured) {  /* single-buffered, or double-buffered without a swap */
        GLint draw_buffer;
        glGetIntegerv(GL_DRAW_BUFFER, &draw_buffer);
        capture((GLenum) draw_buffer);
    }
    write_ppm(path);
}

static void write_feedback(const char *path)
{
    GLboolean rgba;
    glGetBooleanv(GL_RGBA_MODE, &rgba);
    if (!rgba)
        fail(2, "feedback needs an RGBA window (GL_3D_COLOR reports a colour index otherwise)");
    /* A million values hold some 40,000 triangles; an overflow (glRenderMode
     * returns -1) retries display() with four times the room. */
    GLint size = 1 << 20, count;
    GLfloat *buffer;
    for (;;) {
        buffer = malloc((size_t) size * sizeof *buffer);
        if (!buffer)
            fail(4, "out of memory for a %d-value feedback buffer", size);
        glFeedbackBuffer(size, GL_3D_COLOR, buffer);
        glRenderMode(GL_FEEDBACK);
        scene_display();
        count = glRenderMode(GL_RENDER);
        if (count >= 0)
            break;
        free(buffer);
        if (size >= 1 << 28)
            fail(4, "display() overflowed a %d-value feedback buffer", size);
        size *= 4;
    }
    FILE *out = fopen(path, "w");
    if (!out)
        fail(4, "cannot write %s", path);
    const char *problem = print_feedback(out, buffer, count);
    if (problem)
        fail(4, "%s", problem);
    if (ferror(out) | fclose(out))
        fail(4, "failed writing %s", path);
}

/* ---- the replacement main loop ------------------------------------------ */

/* Lets freeglut map the window and learn its size.  The first expose calls
 * note_exposed(); the wait is bounded so a server that never exposes the
 * window still gets its frame, drawn at the requested size. */
static void wait_until_mapped(void)
{
    const struct timespec pause = {0, 1000000};  /* 1 ms */
    for (int tries = 0; tries < 2000 && !window_exposed; tries++) {
        glutMainLoopEvent();
        nanosleep(&pause, NULL);
    }
}

void oneframe_glutMainLoop(void)
{
    const char *image_path = getenv("LEGACYGL_OUT");
    const char *feedback_path = getenv("LEGACYGL_FEEDBACK");
    const char *keys = getenv("LEGACYGL_KEYS");
    const char *clicks_text = getenv("LEGACYGL_CLICKS");
    feedback_mode = feedback_path && *feedback_path;
    if (!feedback_mode && !(image_path && *image_path))
        fail(2, "set LEGACYGL_OUT (image) or LEGACYGL_FEEDBACK (feedback text)");
    if (!scene_display)
        fail(2, "the program registered no display callback");

    /* Check the whole request before drawing anything. */
    keys = keys ? keys : "";
    struct key_event *events = malloc((strlen(keys) + 1) * sizeof *events);
    if (!events)
        fail(4, "out of memory for %zu keys", strlen(keys));
    int event_count = parse_keys(keys, events);
    int clicks = clicks_text && *clicks_text ? parse_clicks(clicks_text) : 0;
    for (int e = 0; e < event_count; e++) {
        if (events[e].special ? !scene_special : !scene_keyboard)
            fail(2, "keys were requested but the program registered no %s callback",
                 events[e].special ? "special-key (glutSpecialFunc)" : "keyboard (glutKeyboardFunc)");
    }
    if (clicks > 0 && !scene_mouse)
        fail(2, "clicks were requested but the program registered no mouse callback");

    wait_until_mapped();
    width = glutGet(GLUT_WINDOW_WIDTH);
    height = glutGet(GLUT_WINDOW_HEIGHT);
    if (scene_reshape)
        scene_reshape(width, height);
    else
        glViewport(0, 0, width, height);  /* GLUT's default reshape */

    int x = width / 2, y = height / 2;
    for (int e = 0; e < event_count; e++) {
        if (events[e].special)
            scene_special(events[e].code, x, y);
        else
            scene_keyboard((unsigned char) events[e].code, x, y);
    }
    for (int c = 0; c < clicks; c++) {
        scene_mouse(GLUT_LEFT_BUTTON, GLUT_DOWN, x, y);
        scene_mouse(GLUT_LEFT_BUTTON, GLUT_UP, x, y);
    }
    free(events);

    phase = DRAWING_FRAME;
    if (feedback_mode)
        write_feedback(feedback_path);
    else
        draw_image(image_path);
    phase = FRAME_DONE;
    exit(0);
}
