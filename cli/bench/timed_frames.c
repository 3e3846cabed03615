/* timed_frames.c: a one-frame GLUT runtime (the oneframe_* entry points of oneframe.h)
 * that times Mesa's frames without process start-up: after the window is mapped and the
 * replayed keys and clicks, display() runs once (written to LEGACYGL_OUT as a PPM when
 * set) and then BENCH_FRAMES more times, each ended by glFinish and timed with a
 * monotonic clock. Standard output gets one JSON object: GL_RENDERER, GL_VERSION, the
 * window size, the first frame's seconds and every timed frame's.
 * Keys: plain characters only (LEGACYGL_KEYS); clicks: LEGACYGL_CLICKS. */
/* Built with -include oneframe.h -include timed_frames.h, as the scene is: undo the renaming
 * so the wrappers reach the real functions. */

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
#undef glShadeModel
#undef glutInitWindowSize
#undef glEnable
#undef glPopAttrib
#undef glDisable
#undef glCullFace

#include <GL/freeglut.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

static void (*scene_display)(void);
static void (*scene_reshape)(int, int);
static void (*scene_keyboard)(unsigned char, int, int);
static void (*scene_mouse)(int, int, int, int);
static int window_exposed, finished;

static void fail(const char *message)
{
    fprintf(stderr, "timed_frames: %s\n", message);
    _exit(2);
}

static void check_finished(void)
{
    if (!finished)
        fail("the program exited before its frames were timed");
}

__attribute__((constructor)) static void install_exit_check(void) { atexit(check_finished); }

static void note_exposed(void) { window_exposed = 1; }

void oneframe_glutDisplayFunc(void (*callback)(void)) { scene_display = callback; glutDisplayFunc(note_exposed); }
void oneframe_glutReshapeFunc(void (*callback)(int, int)) { scene_reshape = callback; }
void oneframe_glutKeyboardFunc(void (*callback)(unsigned char, int, int)) { scene_keyboard = callback; }
void oneframe_glutSpecialFunc(void (*callback)(int, int, int)) { (void) callback; }
void oneframe_glutMouseFunc(void (*callback)(int, int, int, int)) { scene_mouse = callback; }
void oneframe_glutMotionFunc(void (*callback)(int, int)) { (void) callback; }
void oneframe_glutIdleFunc(void (*callback)(void)) { (void) callback; }
void oneframe_glutTimerFunc(unsigned int msecs, void (*callback)(int), int value)
{
    (void) msecs; (void) callback; (void) value;
}
void oneframe_glutPostRedisplay(void) {}
/* Every frame is ended by glFinish in the timing loop; the frame is read from the draw buffer. */
void oneframe_glutSwapBuffers(void) {}

static const char *setting(const char *name)
{
    const char *value = getenv(name);
    return value ? value : "";
}

void bench_glShadeModel(GLenum mode)
{
    const char *forced = setting("BENCH_SHADE");
    if (strcmp(forced, "flat") == 0)
        mode = GL_FLAT;
    else if (strcmp(forced, "smooth") == 0)
        mode = GL_SMOOTH;
    glShadeModel(mode);
}

void bench_glutInitWindowSize(int width, int height)
{
    int w, h;
    if (sscanf(setting("BENCH_SIZE"), "%dx%d", &w, &h) == 2 && w > 0 && h > 0)
        width = w, height = h;
    glutInitWindowSize(width, height);
}

static int lighting_off(void) { return strcmp(setting("BENCH_NO_LIGHTING"), "1") == 0; }

void bench_glEnable(GLenum cap)
{
    if (cap == GL_LIGHTING && lighting_off())
        return;
    glEnable(cap);
}

static int culling_all(void) { return strcmp(setting("BENCH_CULL_ALL"), "1") == 0; }

/* Every polygon culled after the vertices are transformed and lit: the frame is vertex work
 * only, with no rasterisation for the lit and unlit frames' difference to drown in. */
static void cull_all(void)
{
    glEnable(GL_CULL_FACE);
    glCullFace(GL_FRONT_AND_BACK);
}

void bench_glPopAttrib(void)
{
    glPopAttrib();
    if (lighting_off())
        glDisable(GL_LIGHTING);
    if (culling_all())
        cull_all();
}

void bench_glDisable(GLenum cap)
{
    if (cap == GL_CULL_FACE && culling_all())
        return;
    glDisable(cap);
}

void bench_glCullFace(GLenum mode)
{
    glCullFace(culling_all() ? GL_FRONT_AND_BACK : mode);
}

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + t.tv_nsec * 1e-9;
}

static void write_frame(const char *path, int width, int height)
{
    unsigned char *pixels = malloc((size_t) width * height * 3);
    GLint buffer;
    if (!pixels)
        fail("out of memory for the frame");
    glGetIntegerv(GL_DRAW_BUFFER, &buffer);
    glReadBuffer((GLenum) buffer);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, pixels);
    FILE *out = fopen(path, "wb");
    if (!out)
        fail("cannot write the frame");
    fprintf(out, "P6\n%d %d\n255\n", width, height);
    for (int row = height - 1; row >= 0; row--)
        fwrite(pixels + (size_t) row * width * 3, 3, (size_t) width, out);
    fclose(out);
    free(pixels);
}

void oneframe_glutMainLoop(void)
{
    const struct timespec pause = {0, 1000000};
    int frames = atoi(setting("BENCH_FRAMES")), clicks = atoi(setting("LEGACYGL_CLICKS"));
    const char *keys = setting("LEGACYGL_KEYS"), *image = setting("LEGACYGL_OUT");
    if (!scene_display)
        fail("the program registered no display callback");
    if (frames < 1)
        frames = 1;
    for (int tries = 0; tries < 2000 && !window_exposed; tries++) {
        glutMainLoopEvent();
        nanosleep(&pause, NULL);
    }
    int width = glutGet(GLUT_WINDOW_WIDTH), height = glutGet(GLUT_WINDOW_HEIGHT);
    if (scene_reshape)
        scene_reshape(width, height);
    else
        glViewport(0, 0, width, height);
    for (const char *key = keys; *key; key++) {
        if (!scene_keyboard)
            fail("keys were requested but the program has no keyboard callback");
        scene_keyboard((unsigned char) *key, width / 2, height / 2);
    }
    for (int c = 0; c < clicks && scene_mouse; c++) {
        scene_mouse(GLUT_LEFT_BUTTON, GLUT_DOWN, width / 2, height / 2);
        scene_mouse(GLUT_LEFT_BUTTON, GLUT_UP, width / 2, height / 2);
    }
    if (culling_all())
        cull_all();
    double start = now();
    scene_display();
    glFinish();
    double first = now() - start;
    if (*image)
        write_frame(image, width, height);
    printf("{\"renderer\": \"%s\", \"version\": \"%s\", \"size\": [%d, %d], \"first\": %.9f, \"frames\": [",
           (const char *) glGetString(GL_RENDERER), (const char *) glGetString(GL_VERSION), width, height, first);
    for (int f = 0; f < frames; f++) {
        start = now();
        scene_display();
        glFinish();
        printf("%s%.9f", f ? ", " : "", now() - start);
    }
    printf("]}\n");
    fflush(stdout);
    finished = 1;
    exit(0);
}
