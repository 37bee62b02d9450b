#pragma once
// GLSL for versor's one material: Blinn-Phong with directional and ambient
// light, computed in linear light and written as sRGB.
namespace versor::render::shaders {

inline constexpr const char* kVertex = R"glsl(#version 450 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec3 aColor;
uniform mat4 uModel;
uniform mat4 uViewProjection;
uniform mat3 uNormalMatrix;
out vec3 vWorldPosition;
out vec3 vNormal;
out vec3 vColor;
void main() {
    vec4 world = uModel * vec4(aPosition, 1.0);
    vWorldPosition = world.xyz;
    vNormal = uNormalMatrix * aNormal;
    vColor = aColor;
    gl_Position = uViewProjection * world;
}
)glsl";

inline constexpr const char* kFragment = R"glsl(#version 450 core
const int kMaxLights = 8;
in vec3 vWorldPosition;
in vec3 vNormal;
in vec3 vColor;
uniform vec3 uColor;            // sRGB
uniform bool uUseVertexColor;
uniform bool uFlat;
uniform bool uOrthographic;
uniform vec3 uEye;
uniform vec3 uForward;
uniform int uLightCount;
uniform vec3 uTowardLight[kMaxLights];
uniform vec3 uRadiance[kMaxLights];
uniform vec3 uAmbient;
out vec4 fragColor;

vec3 toLinear(vec3 c) { return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), step(0.04045, c)); }
vec3 toSrgb(vec3 c) {
    c = clamp(c, 0.0, 1.0);
    return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, c));
}

void main() {
    vec3 n;
    if (uFlat) {
        // The face's own normal from screen-space derivatives; it faces the viewer.
        n = normalize(cross(dFdx(vWorldPosition), dFdy(vWorldPosition)));
    } else {
        n = normalize(vNormal);
        if (!gl_FrontFacing) n = -n;  // the inside of an open mesh
    }
    vec3 toEye = uOrthographic ? -uForward : normalize(uEye - vWorldPosition);
    vec3 albedo = toLinear(uUseVertexColor ? vColor : uColor);
    vec3 light = uAmbient * albedo;
    for (int i = 0; i < uLightCount; ++i) {
        float diffuse = max(dot(n, uTowardLight[i]), 0.0);
        vec3 halfway = normalize(uTowardLight[i] + toEye);
        float specular = diffuse > 0.0 ? pow(max(dot(n, halfway), 0.0), 64.0) * 0.25 : 0.0;
        light += uRadiance[i] * (diffuse * albedo + specular);
    }
    fragColor = vec4(toSrgb(light), 1.0);
}
)glsl";

}  // namespace versor::render::shaders
