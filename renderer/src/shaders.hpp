#pragma once
// GLSL for versor's one material: Blinn-Phong with directional and ambient
// light, computed in linear light and written as sRGB; the variant for glTF
// parts adds base colour textures, alpha modes, unlit materials and skinning.
//
// llvmpipe runs the fragment shader on the CPU, so it is kept lean: colours
// arrive already linear (converted per object or per vertex, not per
// fragment), the light count is a compile-time constant so the loop unrolls,
// and the specular power is a chain of squarings instead of pow().
#include <string>

namespace versor::render::shaders {

/// The vertex shader. `materials`: the variant for glTF parts, with
/// texcoords and skinning (joint matrices in a uniform block of
/// `maxJoints`); the plain one draws every other mesh.
inline std::string vertex(bool materials, int maxJoints) {
    std::string out = "#version 450 core\n#define MATERIALS " + std::string(materials ? "1" : "0") + "\n#define MAX_JOINTS " +
                      std::to_string(maxJoints > 0 ? maxJoints : 1) + "\n";
    return out + R"glsl(
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec3 aColor;   // sRGB
uniform mat4 uModel;
uniform mat4 uViewProjection;
uniform mat3 uNormalMatrix;
out vec3 vWorldPosition;
out vec3 vNormal;
out vec3 vAlbedo;                      // linear
#if MATERIALS
layout(location = 3) in vec2 aTexcoord;
layout(location = 4) in uvec4 aJoints;
layout(location = 5) in vec4 aWeights;
uniform bool uSkinned;
// world(joint) · inverseBind(joint), per joint of the object's skin.
layout(std140, binding = 0) uniform Joints { mat4 uJoint[MAX_JOINTS]; };
out vec2 vTexcoord;
#endif
void main() {
    vec4 world;
#if MATERIALS
    vTexcoord = aTexcoord;
    if (uSkinned) {
        // glTF 2.0, "Skins": the weighted sum of the joint matrices; the
        // node's own transform is not applied.
        mat4 skin = aWeights.x * uJoint[aJoints.x] + aWeights.y * uJoint[aJoints.y] +
                    aWeights.z * uJoint[aJoints.z] + aWeights.w * uJoint[aJoints.w];
        world = skin * vec4(aPosition, 1.0);
        vNormal = transpose(inverse(mat3(skin))) * aNormal;
    } else
#endif
    {
        world = uModel * vec4(aPosition, 1.0);
        vNormal = uNormalMatrix * aNormal;
    }
    vWorldPosition = world.xyz;
    vAlbedo = mix(aColor / 12.92, pow((aColor + 0.055) / 1.055, vec3(2.4)), step(0.04045, aColor));
    gl_Position = uViewProjection * world;
}
)glsl";
}

/// The fragment shader for `lightCount` directional lights (at least 1
/// slot); `materials` as for vertex(): base colour textures (sampled from an
/// sRGB texture, so in linear light), alpha modes and unlit materials.
inline std::string fragment(int lightCount, bool materials = false) {
    return "#version 450 core\n#define LIGHT_COUNT " + std::to_string(lightCount > 0 ? lightCount : 1) + "\n" +
           "#define HAS_LIGHTS " + std::to_string(lightCount > 0 ? 1 : 0) + "\n#define MATERIALS " + (materials ? "1" : "0") +
           "\n" + R"glsl(
in vec3 vWorldPosition;
in vec3 vNormal;
in vec3 vAlbedo;
uniform vec3 uAlbedo;           // linear
uniform bool uUseVertexColor;
uniform bool uFlat;
uniform bool uOrthographic;
uniform vec3 uEye;
uniform vec3 uForward;
uniform vec3 uTowardLight[LIGHT_COUNT];
uniform vec3 uRadiance[LIGHT_COUNT];
uniform vec3 uAmbient;
#if MATERIALS
in vec2 vTexcoord;
uniform bool uHasTexture;
layout(binding = 1) uniform sampler2D uBaseColor;
uniform float uAlpha;           // baseColorFactor's alpha
uniform int uAlphaMode;         // 0 OPAQUE, 1 MASK, 2 BLEND
uniform float uAlphaCutoff;
uniform bool uUnlit;
#endif
out vec4 fragColor;

vec3 toSrgb(vec3 c) {
    c = clamp(c, 0.0, 1.0);
    return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, c));
}

void main() {
    vec3 albedo = uUseVertexColor ? vAlbedo : uAlbedo;
#if MATERIALS
    float alpha = uAlpha;
    if (uHasTexture) {
        vec4 texel = texture(uBaseColor, vTexcoord);
        albedo *= texel.rgb;
        alpha *= texel.a;
    }
    if (uAlphaMode == 1 && alpha < uAlphaCutoff) discard;
    if (uUnlit) {
        fragColor = uAlphaMode == 2 ? vec4(toSrgb(albedo) * alpha, alpha) : vec4(toSrgb(albedo), 1.0);
        return;
    }
#endif
    vec3 n;
    if (uFlat) {
        // The face's own normal from screen-space derivatives; it faces the viewer.
        n = normalize(cross(dFdx(vWorldPosition), dFdy(vWorldPosition)));
    } else {
        n = normalize(vNormal);
        if (!gl_FrontFacing) n = -n;  // the inside of an open mesh
    }
    vec3 toEye = uOrthographic ? -uForward : normalize(uEye - vWorldPosition);
    vec3 light = uAmbient * albedo;
#if HAS_LIGHTS
    for (int i = 0; i < LIGHT_COUNT; ++i) {
        float diffuse = max(dot(n, uTowardLight[i]), 0.0);
        float s = max(dot(n, normalize(uTowardLight[i] + toEye)), 0.0);
        s *= s; s *= s; s *= s; s *= s; s *= s; s *= s;  // s^64
        light += uRadiance[i] * (diffuse * albedo + (diffuse > 0.0 ? 0.25 * s : 0.0));
    }
#endif
#if MATERIALS
    // BLEND: premultiplied, as the frame is (frame_renderer.cpp blends ONE, ONE_MINUS_SRC_ALPHA).
    if (uAlphaMode == 2) {
        fragColor = vec4(toSrgb(light) * alpha, alpha);
        return;
    }
#endif
    fragColor = vec4(toSrgb(light), 1.0);
}
)glsl";
}

// Resolving multisampled frames: one full-screen triangle whose fragments
// average the samples of their pixel. On llvmpipe this costs a third of
// what glBlitFramebuffer's general-purpose resolve does.
inline constexpr const char* kResolveVertex = R"glsl(#version 450 core
void main() {
    // (-1,-1), (3,-1), (-1,3): one triangle that covers the viewport.
    vec2 p = vec2(float((gl_VertexID & 1) << 2) - 1.0, float((gl_VertexID & 2) << 1) - 1.0);
    gl_Position = vec4(p, 0.0, 1.0);
}
)glsl";

inline std::string resolveFragment(int samples) {
    return "#version 450 core\n#define SAMPLES " + std::to_string(samples) + "\n" + R"glsl(
uniform sampler2DMS uFrame;
out vec4 fragColor;
void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    vec4 sum = vec4(0.0);
    for (int i = 0; i < SAMPLES; ++i) sum += texelFetch(uFrame, p, i);
    fragColor = sum * (1.0 / float(SAMPLES));
}
)glsl";
}

}  // namespace versor::render::shaders
