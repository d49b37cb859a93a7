#version 330 core
// lit: colour = albedo (ambient + diffuse · max(n·l, 0)), with n turned toward the eye.

in vec3 vPositionEye;
in vec3 vNormalEye;
in vec3 vColor;

uniform vec3 uLightDirectionEye;  // unit, toward the light, eye coordinates
uniform float uAmbient;           // the unlit share of the albedo
uniform float uOpacity;           // 1 for the object; the ghosts are faint
uniform vec4 uSolidColor;         // when uSolidColor.a > 0 it replaces the vertex colours

out vec4 fragColor;

void main() {
    vec3 toEye = normalize(-vPositionEye);
    float normalLength = length(vNormalEye);
    // A singular matrix lerp can flatten a face to a line: its cofactor normal is zero, so
    // light it as if it faced the eye.
    vec3 n = normalLength > 1e-8 ? vNormalEye / normalLength : toEye;
    // det < 0 flips cofactor normals; a visible face of a closed object faces the eye.
    n = faceforward(n, -toEye, n);
    float diffuse = max(dot(n, uLightDirectionEye), 0.0);
    vec3 albedo = uSolidColor.a > 0.0 ? uSolidColor.rgb : vColor;
    fragColor = vec4(albedo * (uAmbient + (1.0 - uAmbient) * diffuse), uOpacity);
}
