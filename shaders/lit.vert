#version 330 core
// lit: the cube, the axis triad, the ghosts and the trail marker — flat faces under a key and
// a fill light. colour = albedo (ambient + key · max(n·l_key, 0) + fill · max(n·l_fill, 0)),
// n turned toward the eye. Light only scales the albedo (no specular), so a pixel's colour
// direction still names its face (the render tests rely on it).
// Every face is flat (one normal per face, and M is linear, so a face stays planar), so its
// light is one value: computed here, once per vertex, and passed `flat` — the fragment shader
// only writes it, which under llvmpipe is most of the cube's cost.

layout(location = 0) in vec3 aPosition;  // object coordinates
layout(location = 1) in vec3 aNormal;    // object coordinates, unit, per face
layout(location = 2) in vec3 aColor;     // linear RGB, per face

uniform mat4 uModelView;     // object → eye: V M (M may be a matrix lerp, not a rotation)
uniform mat4 uProjection;    // eye → clip
uniform mat3 uNormalMatrix;  // cof(V M) = det(V M) (V M)⁻ᵀ: transforms normals, defined even
                             // where V M is singular
uniform vec3 uKeyDirectionEye;   // unit, toward the key light (upper right), eye coordinates
uniform vec3 uFillDirectionEye;  // unit, toward the weaker fill light (left)
uniform vec3 uLightStrengths;    // (ambient, key, fill)
uniform float uOpacity;          // 1 for the object; the ghosts are faint
uniform vec4 uSolidColor;        // when uSolidColor.a > 0 it replaces the vertex colours

flat out vec4 vColor;  // the face's lit colour (the provoking vertex's; all of a face's agree)

void main() {
    vec4 positionEye = uModelView * vec4(aPosition, 1.0);
    vec3 toEye = normalize(-positionEye.xyz);
    vec3 normalEye = uNormalMatrix * aNormal;
    float normalLength = length(normalEye);
    // A singular matrix lerp can flatten a face to a line: its cofactor normal is zero, so
    // light it as if it faced the eye.
    vec3 n = normalLength > 1e-8 ? normalEye / normalLength : toEye;
    // det < 0 flips cofactor normals; a visible face of a closed object faces the eye (the
    // sign of n·toEye is the same at every point of a planar face the eye is not in).
    n = faceforward(n, -toEye, n);
    float light = uLightStrengths.x + uLightStrengths.y * max(dot(n, uKeyDirectionEye), 0.0) +
                  uLightStrengths.z * max(dot(n, uFillDirectionEye), 0.0);
    vec3 albedo = uSolidColor.a > 0.0 ? uSolidColor.rgb : aColor;
    vColor = vec4(albedo * light, uOpacity);
    gl_Position = uProjection * positionEye;
}
