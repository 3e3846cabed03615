/* phong.c: the per-fragment lighting program behind phong.h (see there).
 *
 * Definition of Phong mode (the Blender side implements the same):
 * - the vertex stage passes the eye-space position (not divided by w, as GL's
 *   per-vertex equation uses it), the normal GL's per-vertex equation would
 *   use (gl_NormalMatrix · n, then normalised under GL_NORMALIZE, scaled by
 *   the rescale factor under GL_RESCALE_NORMAL, otherwise raw) and the vertex
 *   colour (for colour material, and as the colour when lighting is off);
 * - the fragment stage evaluates the GL 1.x equation with the interpolated
 *   values, renormalising the normal only under GL_NORMALIZE; with two-sided
 *   lighting a back-facing fragment takes the back material and the negated
 *   normal (points and lines are front-facing: llvmpipe sets gl_FrontFacing
 *   true on them, and its fixed function lights them with the front material,
 *   tests/test_line_facing.py); primary and secondary colours are clamped as
 *   GL clamps them and added; the shade model is ignored.  Lighting off: the interpolated colour;
 * - fog (GL_FOG) as Mesa's fixed function applies it: the vertex stage passes
 *   |z_eye| (the eye position's z, not divided by w), the fragment stage takes
 *   the factor from it interpolated (linear (end - z) / (end - start), exp
 *   2^(-z density log2 e), exp2 2^(-(z density / sqrt(ln 2))^2), clamped to
 *   [0, 1]) and mixes the colour's red, green and blue towards gl_Fog.color
 *   (the colour sum as it is: with the separate specular colour up to 2,
 *   which the frame clamps after fog, as measured with fixed function);
 *   alpha stays;
 * - user clip planes (glClipPlane) clip as fixed function does: the vertex stage
 *   writes gl_ClipVertex, the eye-space position GL's planes are compared with
 *   (GLSL leaves user clipping undefined without it; measured, Mesa then drops
 *   the whole cut sphere of tests/scenes/clipsphere.c).
 * The equation follows the lighting core (addon/lighting/equation.py): the
 * specular term needs n·VP > 0; shininess 0 makes its factor 1; directional
 * lights are not attenuated; the spot test is strict against the cutoff's
 * cosine clamped at 0; a zero-length direction stays zero.
 *
 * Exit status 5: the program did not compile or link (the log is printed).
 */
#include "phong.h"

#undef glutCreateWindow
#undef glEnable
#undef glDisable
#undef glLightModeli
#undef glLightModelf
#undef glLightModeliv
#undef glLightModelfv
#undef glColorMaterial
#undef glFogi
#undef glFogf
#undef glFogiv
#undef glFogfv
#undef glPopAttrib

#include <GL/glut.h>
#include <GL/glext.h>
#include <stdio.h>
#include <stdlib.h>

static const char *VERTEX_SHADER =
    "#version 120\n"
    "uniform bool u_normalize;\n"
    "uniform bool u_rescale_normal;\n"
    "varying vec3 v_eye;\n"
    "varying vec3 v_normal;\n"
    "varying vec4 v_color;\n"
    "varying float v_fog;\n"
    "void main() {\n"
    "    vec4 eye = gl_ModelViewMatrix * gl_Vertex;\n"
    "    v_fog = abs(eye.z);\n"
    "    vec3 n = gl_NormalMatrix * gl_Normal;\n"
    "    if (u_normalize) {\n"
    "        float len = length(n);\n"
    "        n = len > 0.0 ? n / len : n;\n"
    "    } else if (u_rescale_normal) {\n"
    "        float len = length(gl_NormalMatrix[2]);\n"  /* the inverse's third row */
    "        n = len > 0.0 ? n / len : n;\n"
    "    }\n"
    "    v_eye = eye.xyz;\n"
    "    v_normal = n;\n"
    "    v_color = gl_Color;\n"
    "    gl_FrontColor = gl_Color;\n"
    "    gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;\n"
    "    gl_ClipVertex = eye;\n"  /* user clip planes clip in eye space, as fixed function does */
    "}\n";

static const char *FRAGMENT_SHADER =
    "#version 120\n"
    "uniform bool u_lighting;\n"
    "uniform bool u_light_on[8];\n"
    "uniform bool u_normalize;\n"
    "uniform bool u_local_viewer;\n"
    "uniform bool u_two_side;\n"
    "uniform bool u_separate_specular;\n"
    "uniform bool u_color_material;\n"
    "uniform bool u_color_material_front;\n"
    "uniform bool u_color_material_back;\n"
    "uniform int u_color_material_mode;\n"  /* 0 ambient, 1 diffuse, 2 specular, 3 emission, 4 both */
    "uniform bool u_fog;\n"
    "uniform int u_fog_mode;\n"  /* 0 linear, 1 exp, 2 exp2 */
    "varying vec3 v_eye;\n"
    "varying vec3 v_normal;\n"
    "varying vec4 v_color;\n"
    "varying float v_fog;\n"
    "vec3 unit(vec3 v) { float len = length(v); return len > 0.0 ? v / len : v; }\n"
    "vec4 fogged(vec4 color) {\n"
    "    if (!u_fog) return color;\n"
    "    float f;\n"
    "    if (u_fog_mode == 0) f = (gl_Fog.end - v_fog) * gl_Fog.scale;\n"
    "    else if (u_fog_mode == 1) f = exp2(-v_fog * gl_Fog.density * 1.4426950409);\n"
    "    else { float t = v_fog * gl_Fog.density * 1.2011224088; f = exp2(-t * t); }\n"
    "    f = clamp(f, 0.0, 1.0);\n"
    "    return vec4(mix(gl_Fog.color.rgb, color.rgb, f), color.a);\n"
    "}\n"
    "vec4 lit_color();\n"
    "void main() { gl_FragColor = fogged(lit_color()); }\n"
    "vec4 lit_color() {\n"
    "    if (!u_lighting) return clamp(v_color, 0.0, 1.0);\n"
    "    bool back = u_two_side && !gl_FrontFacing;\n"
    "    vec3 n = u_normalize ? unit(v_normal) : v_normal;\n"
    "    if (back) n = -n;\n"
    "    vec4 ambient = back ? gl_BackMaterial.ambient : gl_FrontMaterial.ambient;\n"
    "    vec4 diffuse = back ? gl_BackMaterial.diffuse : gl_FrontMaterial.diffuse;\n"
    "    vec4 specular = back ? gl_BackMaterial.specular : gl_FrontMaterial.specular;\n"
    "    vec4 emission = back ? gl_BackMaterial.emission : gl_FrontMaterial.emission;\n"
    "    float shininess = back ? gl_BackMaterial.shininess : gl_FrontMaterial.shininess;\n"
    "    if (u_color_material && (back ? u_color_material_back : u_color_material_front)) {\n"
    "        if (u_color_material_mode == 0 || u_color_material_mode == 4) ambient = v_color;\n"
    "        if (u_color_material_mode == 1 || u_color_material_mode == 4) diffuse = v_color;\n"
    "        if (u_color_material_mode == 2) specular = v_color;\n"
    "        if (u_color_material_mode == 3) emission = v_color;\n"
    "    }\n"
    "    vec3 primary = emission.rgb + gl_LightModel.ambient.rgb * ambient.rgb;\n"
    "    vec3 secondary = vec3(0.0);\n"
    "    for (int i = 0; i < 8; i++) {\n"
    "        if (!u_light_on[i]) continue;\n"
    "        vec4 position = gl_LightSource[i].position;\n"
    "        vec3 to_light;\n"
    "        float strength = 1.0;\n"
    "        if (position.w == 0.0) {\n"
    "            to_light = unit(position.xyz);\n"
    "        } else {\n"
    "            vec3 offset = position.xyz / position.w - v_eye;\n"
    "            float d = length(offset);\n"
    "            to_light = unit(offset);\n"
    "            strength = 1.0 / (gl_LightSource[i].constantAttenuation\n"
    "                              + gl_LightSource[i].linearAttenuation * d\n"
    "                              + gl_LightSource[i].quadraticAttenuation * d * d);\n"
    "        }\n"
    "        if (gl_LightSource[i].spotCutoff != 180.0) {\n"
    "            float spot = dot(-to_light, unit(gl_LightSource[i].spotDirection));\n"
    "            strength *= spot > max(gl_LightSource[i].spotCosCutoff, 0.0)\n"
    "                ? pow(max(spot, 0.0), gl_LightSource[i].spotExponent) : 0.0;\n"
    "        }\n"
    "        vec3 half_vector = u_local_viewer ? unit(to_light - unit(v_eye))\n"
    "                                          : unit(to_light + vec3(0.0, 0.0, 1.0));\n"
    "        float n_dot_l = dot(n, to_light);\n"
    "        float n_dot_h = dot(n, half_vector);\n"
    "        float specular_factor = 0.0;\n"
    "        if (n_dot_l > 0.0)\n"
    "            specular_factor = shininess == 0.0 ? 1.0 : pow(max(n_dot_h, 0.0), shininess);\n"
    "        primary += strength * (gl_LightSource[i].ambient.rgb * ambient.rgb\n"
    "                               + max(n_dot_l, 0.0) * gl_LightSource[i].diffuse.rgb * diffuse.rgb);\n"
    "        secondary += strength * specular_factor * gl_LightSource[i].specular.rgb * specular.rgb;\n"
    "    }\n"
    /* the colour sum fog sees: up to 2 with the separate specular colour (the frame clamps) */
    "    vec3 color = u_separate_specular ? clamp(primary, 0.0, 1.0) + clamp(secondary, 0.0, 1.0)\n"
    "                                     : clamp(primary + secondary, 0.0, 1.0);\n"
    "    return vec4(color, clamp(diffuse.a, 0.0, 1.0));\n"
    "}\n";

/* The fixed-function state the built-ins do not show, with GL's defaults. */
static struct {
    int lighting, light_on[8], normalize, rescale_normal;
    int local_viewer, two_side, separate_specular;
    int color_material;
    GLenum color_material_face, color_material_mode;
    int fog;
    GLenum fog_mode;
} state = {0, {0}, 0, 0, 0, 0, 0, 0, GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, 0, GL_EXP};

static GLuint program;

static GLint location(const char *name)
{
    return glGetUniformLocation(program, name);
}

static void update_uniforms(void)
{
    if (!program)
        return;  /* before the window exists there is no context; the state is kept */
    char name[32];
    glUniform1i(location("u_lighting"), state.lighting);
    for (int i = 0; i < 8; i++) {
        snprintf(name, sizeof name, "u_light_on[%d]", i);
        glUniform1i(location(name), state.light_on[i]);
    }
    glUniform1i(location("u_normalize"), state.normalize);
    glUniform1i(location("u_rescale_normal"), state.rescale_normal);
    glUniform1i(location("u_local_viewer"), state.local_viewer);
    glUniform1i(location("u_two_side"), state.two_side);
    glUniform1i(location("u_separate_specular"), state.separate_specular);
    glUniform1i(location("u_color_material"), state.color_material);
    glUniform1i(location("u_color_material_front"), state.color_material_face != GL_BACK);
    glUniform1i(location("u_color_material_back"), state.color_material_face != GL_FRONT);
    int mode = 4;
    switch (state.color_material_mode) {
    case GL_AMBIENT: mode = 0; break;
    case GL_DIFFUSE: mode = 1; break;
    case GL_SPECULAR: mode = 2; break;
    case GL_EMISSION: mode = 3; break;
    default: mode = 4; break;
    }
    glUniform1i(location("u_color_material_mode"), mode);
    glUniform1i(location("u_fog"), state.fog);
    glUniform1i(location("u_fog_mode"), state.fog_mode == GL_LINEAR ? 0 : state.fog_mode == GL_EXP ? 1 : 2);
}

static GLuint compile(GLenum kind, const char *source)
{
    GLuint shader = glCreateShader(kind);
    glShaderSource(shader, 1, &source, NULL);
    glCompileShader(shader);
    GLint ok;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[4096];
        glGetShaderInfoLog(shader, sizeof log, NULL, log);
        fprintf(stderr, "phong: the %s shader does not compile:\n%s\n",
                kind == GL_VERTEX_SHADER ? "vertex" : "fragment", log);
        _exit(5);
    }
    return shader;
}

static void install_program(void)
{
    program = glCreateProgram();
    glAttachShader(program, compile(GL_VERTEX_SHADER, VERTEX_SHADER));
    glAttachShader(program, compile(GL_FRAGMENT_SHADER, FRAGMENT_SHADER));
    glLinkProgram(program);
    GLint ok;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[4096];
        glGetProgramInfoLog(program, sizeof log, NULL, log);
        fprintf(stderr, "phong: the program does not link:\n%s\n", log);
        _exit(5);
    }
    glUseProgram(program);
    update_uniforms();
}

int phong_glutCreateWindow(const char *title)
{
    int window = glutCreateWindow(title);
    install_program();
    return window;
}

/* Records a capability the program must know; 1 if it is one. */
static int track_capability(GLenum cap, int on)
{
    if (cap >= GL_LIGHT0 && cap < GL_LIGHT0 + 8)
        state.light_on[cap - GL_LIGHT0] = on;
    else if (cap == GL_LIGHTING)
        state.lighting = on;
    else if (cap == GL_NORMALIZE)
        state.normalize = on;
    else if (cap == GL_RESCALE_NORMAL)
        state.rescale_normal = on;
    else if (cap == GL_COLOR_MATERIAL)
        state.color_material = on;
    else if (cap == GL_FOG)
        state.fog = on;
    else
        return 0;
    return 1;
}

void phong_glEnable(GLenum cap)
{
    glEnable(cap);
    if (track_capability(cap, 1))
        update_uniforms();
}

void phong_glDisable(GLenum cap)
{
    glDisable(cap);
    if (track_capability(cap, 0))
        update_uniforms();
}

static void track_light_model(GLenum pname, double value)
{
    if (pname == GL_LIGHT_MODEL_LOCAL_VIEWER)
        state.local_viewer = value != 0.0;
    else if (pname == GL_LIGHT_MODEL_TWO_SIDE)
        state.two_side = value != 0.0;
    else if (pname == GL_LIGHT_MODEL_COLOR_CONTROL) {
        if ((GLenum) value == GL_SEPARATE_SPECULAR_COLOR)
            state.separate_specular = 1;
        else if ((GLenum) value == GL_SINGLE_COLOR)
            state.separate_specular = 0;  /* anything else is GL_INVALID_ENUM: no change */
    } else
        return;
    update_uniforms();
}

void phong_glLightModeli(GLenum pname, GLint param)
{
    glLightModeli(pname, param);
    track_light_model(pname, param);
}

void phong_glLightModelf(GLenum pname, GLfloat param)
{
    glLightModelf(pname, param);
    track_light_model(pname, param);
}

void phong_glLightModeliv(GLenum pname, const GLint *params)
{
    glLightModeliv(pname, params);
    if (pname != GL_LIGHT_MODEL_AMBIENT)
        track_light_model(pname, params[0]);
}

void phong_glLightModelfv(GLenum pname, const GLfloat *params)
{
    glLightModelfv(pname, params);
    if (pname != GL_LIGHT_MODEL_AMBIENT)
        track_light_model(pname, params[0]);
}

void phong_glColorMaterial(GLenum face, GLenum mode)
{
    glColorMaterial(face, mode);
    int valid_face = face == GL_FRONT || face == GL_BACK || face == GL_FRONT_AND_BACK;
    int valid_mode = mode == GL_AMBIENT || mode == GL_DIFFUSE || mode == GL_SPECULAR
                     || mode == GL_EMISSION || mode == GL_AMBIENT_AND_DIFFUSE;
    if (valid_face && valid_mode) {
        state.color_material_face = face;
        state.color_material_mode = mode;
        update_uniforms();
    }
}

/* Fog: the mode (the other parameters reach GLSL through gl_Fog). */
static void track_fog_mode(GLenum pname, double value)
{
    GLenum mode = (GLenum) value;
    if (pname == GL_FOG_MODE && (mode == GL_LINEAR || mode == GL_EXP || mode == GL_EXP2)) {
        state.fog_mode = mode;
        update_uniforms();
    }
}

void phong_glFogi(GLenum pname, GLint param)
{
    glFogi(pname, param);
    track_fog_mode(pname, param);
}

void phong_glFogf(GLenum pname, GLfloat param)
{
    glFogf(pname, param);
    track_fog_mode(pname, param);
}

void phong_glFogiv(GLenum pname, const GLint *params)
{
    glFogiv(pname, params);
    track_fog_mode(pname, params[0]);
}

void phong_glFogfv(GLenum pname, const GLfloat *params)
{
    glFogfv(pname, params);
    track_fog_mode(pname, params[0]);
}

/* glPopAttrib may restore GL_FOG and its mode: read them back. */
void phong_glPopAttrib(void)
{
    glPopAttrib();
    GLint mode;
    glGetIntegerv(GL_FOG_MODE, &mode);
    state.fog = glIsEnabled(GL_FOG);
    state.fog_mode = (GLenum) mode;
    update_uniforms();
}
