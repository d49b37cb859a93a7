#version 330 core
// lit: the cube, the axis triad, the ghosts and the trail marker — flat faces under one
// directional light. Positions go object → eye → clip; normals through the cofactor matrix.

layout(location = 0) in vec3 aPosition;  // object coordinates
layout(location = 1) in vec3 aNormal;    // object coordinates, unit, per face
layout(location = 2) in vec3 aColor;     // linear RGB, per face

uniform mat4 uModelView;     // object → eye: V M (M may be a matrix lerp, not a rotation)
uniform mat4 uProjection;    // eye → clip
uniform mat3 uNormalMatrix;  // cof(V M) = det(V M) (V M)⁻ᵀ: transforms normals, defined even
                             // where V M is singular; the fragment shader normalizes and orients

out vec3 vPositionEye;
out vec3 vNormalEye;
out vec3 vColor;

void main() {
    vec4 positionEye = uModelView * vec4(aPosition, 1.0);
    vPositionEye = positionEye.xyz;
    vNormalEye = uNormalMatrix * aNormal;
    vColor = aColor;
    gl_Position = uProjection * positionEye;
}
