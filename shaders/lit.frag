#version 330 core
// lit: colour = albedo (ambient + key · max(n·l_key, 0) + fill · max(n·l_fill, 0)), with n
// turned toward the eye. Light only scales the albedo (no specular), so a pixel's colour
// direction still names its face (the render tests rely on it).

in vec3 vPositionEye;
in vec3 vNormalEye;
in vec3 vColor;

uniform vec3 uKeyDirectionEye;   // unit, toward the key light (upper right), eye coordinates
uniform vec3 uFillDirectionEye;  // unit, toward the weaker fill light (left)
uniform vec3 uLightStrengths;    // (ambient, key, fill)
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
    float light = uLightStrengths.x + uLightStrengths.y * max(dot(n, uKeyDirectionEye), 0.0) +
                  uLightStrengths.z * max(dot(n, uFillDirectionEye), 0.0);
    vec3 albedo = uSolidColor.a > 0.0 ? uSolidColor.rgb : vColor;
    fragColor = vec4(albedo * light, uOpacity);
}
