/* libfixel-gl: lights, materials, the light model and fog (integer only). */
#include <string.h>
#include "fxgl_internal.h"

fx_enum fxgl_map_light(GLenum light)
{
    return light >= GL_LIGHT0 && light <= GL_LIGHT7 ? (fx_enum)(FX_LIGHT0 + (light - GL_LIGHT0)) : (fx_enum)0;
}

fx_enum fxgl_map_light_param(GLenum pname)
{
    switch (pname) {
    case GL_AMBIENT: return FX_AMBIENT;
    case GL_DIFFUSE: return FX_DIFFUSE;
    case GL_SPECULAR: return FX_SPECULAR;
    case GL_POSITION: return FX_POSITION;
    case GL_SPOT_DIRECTION: return FX_SPOT_DIRECTION;
    case GL_SPOT_EXPONENT: return FX_SPOT_EXPONENT;
    case GL_SPOT_CUTOFF: return FX_SPOT_CUTOFF;
    case GL_CONSTANT_ATTENUATION: return FX_CONSTANT_ATTENUATION;
    case GL_LINEAR_ATTENUATION: return FX_LINEAR_ATTENUATION;
    case GL_QUADRATIC_ATTENUATION: return FX_QUADRATIC_ATTENUATION;
    case GL_EMISSION: return FX_EMISSION;
    case GL_SHININESS: return FX_SHININESS;
    case GL_AMBIENT_AND_DIFFUSE: return FX_AMBIENT_AND_DIFFUSE;
    default: return (fx_enum)0;
    }
}

/* Values a light or material parameter takes. */
static int param_count(GLenum pname)
{
    switch (pname) {
    case GL_AMBIENT: case GL_DIFFUSE: case GL_SPECULAR: case GL_POSITION: case GL_EMISSION:
    case GL_AMBIENT_AND_DIFFUSE: return 4;
    case GL_SPOT_DIRECTION: return 3;
    default: return 1;
    }
}

void glLightxv(GLenum light, GLenum pname, const GLfixed *params)
{
    int32_t args[6];
    fx_enum l = fxgl_map_light(light), p = fxgl_map_light_param(pname);
    int n = param_count(pname);
    FXGL_CTX(gl);
    if (!params) {
        fxgl_error(gl, GL_INVALID_VALUE);
        return;
    }
    args[0] = (int32_t)light; args[1] = (int32_t)pname;
    memcpy(args + 2, params, (size_t)n * sizeof args[0]);
    if (fxgl_record(gl, FXGL_OP_LIGHT, 2 + n, args))
        return;
    if (!l || !p || p == FX_EMISSION || p == FX_SHININESS || p == FX_AMBIENT_AND_DIFFUSE) {
        fxgl_error(gl, GL_INVALID_ENUM);
        return;
    }
    fx_light(&gl->fx, l, p, params);
}

void glGetLightxv(GLenum light, GLenum pname, GLfixed *params)
{
    fx_enum l = fxgl_map_light(light), p = fxgl_map_light_param(pname);
    FXGL_CTX(gl);
    if (!l || !p || p == FX_EMISSION || p == FX_SHININESS || p == FX_AMBIENT_AND_DIFFUSE) {
        fxgl_error(gl, GL_INVALID_ENUM);
        return;
    }
    fx_get_light(&gl->fx, l, p, params);
}

void glGetMaterialxv(GLenum face, GLenum pname, GLfixed *params)
{
    fx_enum p = fxgl_map_light_param(pname);
    FXGL_CTX(gl);
    if ((face != GL_FRONT && face != GL_BACK) ||
        (p != FX_AMBIENT && p != FX_DIFFUSE && p != FX_SPECULAR && p != FX_EMISSION && p != FX_SHININESS)) {
        fxgl_error(gl, GL_INVALID_ENUM);
        return;
    }
    fx_get_material(&gl->fx, face == GL_FRONT ? FX_FRONT : FX_BACK, p, params);
}

void glLightx(GLenum light, GLenum pname, GLfixed param)
{
    FXGL_CTX(gl);
    if (param_count(pname) != 1) {
        fxgl_error(gl, GL_INVALID_ENUM);
        return;
    }
    glLightxv(light, pname, &param);
}

void glMaterialxv(GLenum face, GLenum pname, const GLfixed *params)
{
    int32_t args[6];
    fx_enum f = fxgl_map_face(face), p = fxgl_map_light_param(pname);
    int n = param_count(pname);
    FXGL_CTX(gl);
    if (!params) {
        fxgl_error(gl, GL_INVALID_VALUE);
        return;
    }
    args[0] = (int32_t)face; args[1] = (int32_t)pname;
    memcpy(args + 2, params, (size_t)n * sizeof args[0]);
    if (fxgl_record(gl, FXGL_OP_MATERIAL, 2 + n, args))
        return;
    if (!f || (p != FX_AMBIENT && p != FX_DIFFUSE && p != FX_SPECULAR && p != FX_EMISSION &&
               p != FX_SHININESS && p != FX_AMBIENT_AND_DIFFUSE)) {
        fxgl_error(gl, GL_INVALID_ENUM);
        return;
    }
    /* a material change between glBegin and glEnd applies from the next vertex on */
    if (gl->prim != FXGL_NO_PRIM)
        fxgl_flush_batch(gl, 0);
    fx_material(&gl->fx, f, p, params);
}

void glMaterialx(GLenum face, GLenum pname, GLfixed param)
{
    FXGL_CTX(gl);
    if (pname != GL_SHININESS) {
        fxgl_error(gl, GL_INVALID_ENUM);
        return;
    }
    glMaterialxv(face, pname, &param);
}

void glLightModelxv(GLenum pname, const GLfixed *params)
{
    int32_t args[5];
    FXGL_CTX(gl);
    if (!params) {
        fxgl_error(gl, GL_INVALID_VALUE);
        return;
    }
    args[0] = (int32_t)pname;
    memcpy(args + 1, params, (size_t)(pname == GL_LIGHT_MODEL_AMBIENT ? 4 : 1) * sizeof args[0]);
    if (fxgl_record(gl, FXGL_OP_LIGHT_MODEL, pname == GL_LIGHT_MODEL_AMBIENT ? 5 : 2, args))
        return;
    switch (pname) {
    case GL_LIGHT_MODEL_AMBIENT: fx_light_model(&gl->fx, FX_LIGHT_MODEL_AMBIENT, params); break;
    case GL_LIGHT_MODEL_TWO_SIDE: fx_light_model(&gl->fx, FX_LIGHT_MODEL_TWO_SIDE, params); break;
    case GL_LIGHT_MODEL_LOCAL_VIEWER: fx_light_model(&gl->fx, FX_LIGHT_MODEL_LOCAL_VIEWER, params); break;
    default: fxgl_error(gl, GL_INVALID_ENUM); break;
    }
}

void glLightModelx(GLenum pname, GLfixed param)
{
    FXGL_CTX(gl);
    if (pname == GL_LIGHT_MODEL_AMBIENT) {
        fxgl_error(gl, GL_INVALID_ENUM);
        return;
    }
    glLightModelxv(pname, &param);
}

void glColorMaterial(GLenum face, GLenum mode)
{
    int32_t args[2];
    fx_enum f = fxgl_map_face(face), m = fxgl_map_light_param(mode);
    FXGL_CTX(gl);
    args[0] = (int32_t)face; args[1] = (int32_t)mode;
    if (fxgl_record(gl, FXGL_OP_COLOR_MATERIAL, 2, args))
        return;
    if (!f || (m != FX_AMBIENT && m != FX_DIFFUSE && m != FX_SPECULAR && m != FX_EMISSION &&
               m != FX_AMBIENT_AND_DIFFUSE)) {
        fxgl_error(gl, GL_INVALID_ENUM);
        return;
    }
    fx_color_material(&gl->fx, f, m);
}

/* ---- fog ------------------------------------------------------------------------- */
void glFogxv(GLenum pname, const GLfixed *params)
{
    int32_t args[5];
    FXGL_CTX(gl);
    if (!params) {
        fxgl_error(gl, GL_INVALID_VALUE);
        return;
    }
    args[0] = (int32_t)pname;
    memcpy(args + 1, params, (pname == GL_FOG_COLOR ? 4u : 1u) * sizeof args[0]);
    if (fxgl_record(gl, FXGL_OP_FOG, pname == GL_FOG_COLOR ? 5 : 2, args))
        return;
    switch (pname) {
    case GL_FOG_MODE:
        /* ES passes the mode as its integer value */
        if (params[0] != GL_LINEAR && params[0] != GL_EXP && params[0] != GL_EXP2) {
            fxgl_error(gl, GL_INVALID_ENUM);
            return;
        }
        gl->fog_mode = (uint16_t)params[0];
        fx_fog_mode(&gl->fx, params[0] == GL_LINEAR ? FX_LINEAR : params[0] == GL_EXP ? FX_EXP : FX_EXP2);
        return;
    case GL_FOG_DENSITY:
        if (params[0] < 0) {
            fxgl_error(gl, GL_INVALID_VALUE);
            return;
        }
        gl->fog_density = params[0];
        break;
    case GL_FOG_START: gl->fog_start = params[0]; break;
    case GL_FOG_END: gl->fog_end = params[0]; break;
    case GL_FOG_COLOR:
        memcpy(gl->fog_color, params, sizeof gl->fog_color);
        fx_fog_color(&gl->fx, params[0], params[1], params[2], params[3]);
        return;
    default:
        fxgl_error(gl, GL_INVALID_ENUM);
        return;
    }
    fx_fog_params(&gl->fx, gl->fog_density, gl->fog_start, gl->fog_end);
}

void glFogx(GLenum pname, GLfixed param)
{
    FXGL_CTX(gl);
    if (pname == GL_FOG_COLOR) {
        fxgl_error(gl, GL_INVALID_ENUM);
        return;
    }
    glFogxv(pname, &param);
}
