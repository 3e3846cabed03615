/* cconstructs_materials.h: the material table of cconstructs.c, included
 * from beside the script ("#include" with quotes). */
#ifndef CCONSTRUCTS_MATERIALS_H
#define CCONSTRUCTS_MATERIALS_H

#include <GL/gl.h>

typedef enum { BRASS, JADE, RUBY, PEARL, MATERIAL_COUNT } MaterialName;

typedef struct {
    const char *name;
    GLfloat ambient[4], diffuse[4], specular[4];
    GLfloat shininess;
} MaterialDef;

static const MaterialDef MATERIALS[MATERIAL_COUNT] = {
    {"brass", {0.33f, 0.22f, 0.03f, 1.0f}, {0.78f, 0.57f, 0.11f, 1.0f}, {0.99f, 0.94f, 0.81f, 1.0f}, 27.9f},
    {"jade", {0.135f, 0.2225f, 0.1575f, 1.0f}, {0.54f, 0.89f, 0.63f, 1.0f}, {0.316f, 0.316f, 0.316f, 1.0f}, 12.8f},
    {"ruby", {0.1745f, 0.01175f, 0.01175f, 1.0f}, {0.614f, 0.0414f, 0.0414f, 1.0f}, {0.728f, 0.627f, 0.627f, 1.0f}, 76.8f},
    {"pearl", {0.25f, 0.207f, 0.207f, 1.0f}, {1.0f, 0.829f, 0.829f, 1.0f}, {0.297f, 0.297f, 0.297f, 1.0f}, 11.3f},
};

#define MATERIAL_OF(index) (&MATERIALS[(index) % MATERIAL_COUNT])

#endif
