/* Plastics and rubbers of the Red Book's teapots.c, as a C header of GL materials.
 * Read with ./legacygl convert materials.h -o materials.json: the interpreter evaluates these
 * initialisers (nothing else), so 0.25 * 128 is computed as C computes it.
 * shininess: gl
 */
#include <GL/gl.h>

/* One array per part, PREFIX_PART -> material PREFIX. */
static const GLfloat red_plastic_ambient[] = {0.0, 0.0, 0.0, 1.0};
static const GLfloat red_plastic_diffuse[] = {0.5, 0.0, 0.0, 1.0};
static const GLfloat red_plastic_specular[] = {0.7, 0.6, 0.6, 1.0};
static const GLfloat red_plastic_shininess = 0.25 * 128;

static const GLfloat cyan_plastic_ambient[4] = {0.0f, 0.1f, 0.06f, 1.0f};
static const GLfloat cyan_plastic_diffuse[4] = {0.0f, 0.50980392f, 0.50980392f, 1.0f};
static const GLfloat cyan_plastic_specular[4] = {0.50196078f, 0.50196078f, 0.50196078f, 1.0f};
static const GLfloat cyan_plastic_shininess[] = {0.25 * 128};

/* The Red Book's light.c material: its arrays make the material "mat". */
GLfloat mat_specular[] = {1.0, 1.0, 1.0, 1.0};
GLfloat mat_shininess[] = {50.0};

/* A struct per material, and an array of them named by their name member. */
struct gl_material {
    const char *name;
    GLfloat ambient[4], diffuse[4], specular[4], emission[4];
    GLfloat shininess;
};

struct gl_material white_plastic = {
    "white plastic", {0.0, 0.0, 0.0, 1.0}, {0.55, 0.55, 0.55, 1.0}, {0.70, 0.70, 0.70, 1.0},
    {0.0, 0.0, 0.0, 1.0}, 0.25 * 128};

struct gl_material rubbers[] = {
    {"black rubber", {0.02, 0.02, 0.02, 1.0}, {0.01, 0.01, 0.01, 1.0}, {0.4, 0.4, 0.4, 1.0},
     {0.0, 0.0, 0.0, 1.0}, 0.078125 * 128},
    {.name = "red rubber", .ambient = {0.05, 0.0, 0.0, 1.0}, .diffuse = {0.5, 0.4, 0.4, 1.0},
     .specular = {0.7, 0.04, 0.04, 1.0}, .emission = {0.0, 0.0, 0.0, 1.0}, .shininess = 0.078125 * 128},
};
