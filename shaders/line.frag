#version 330 core
// line: the interpolated vertex colour; with uFadeRadius = R > 0 its alpha fades as
// alpha · (1 − r/R)², r = √(x² + z²) of the fragment's object position (the ground grid).

in vec4 vColor;
in vec3 vPosition;

uniform float uFadeRadius;  // 0: no fade

out vec4 fragColor;

void main() {
    fragColor = vColor;
    if (uFadeRadius > 0.0) {
        float rim = 1.0 - min(length(vPosition.xz) / uFadeRadius, 1.0);
        fragColor.a *= rim * rim;
    }
}
