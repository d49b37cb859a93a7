#version 330 core
// line: each segment p0p1 becomes a quad uWidthPixels wide with square caps (half a width
// past each end, closing the joints of a polyline). Core profile has no wide lines.

layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;

uniform vec2 uViewportSize;  // pixels
uniform float uWidthPixels;

in vec4 vColor[];
out vec4 gColor;

void main() {
    vec4 p0 = gl_in[0].gl_Position;
    vec4 p1 = gl_in[1].gl_Position;
    vec4 c0 = vColor[0];
    vec4 c1 = vColor[1];
    // Clip against the near plane z = −w first: past it the division by w flips the segment.
    float d0 = p0.z + p0.w;
    float d1 = p1.z + p1.w;
    if (d0 < 0.0 && d1 < 0.0) return;
    if (d0 < 0.0) {
        float t = d0 / (d0 - d1);
        p0 = mix(p0, p1, t);
        c0 = mix(c0, c1, t);
    } else if (d1 < 0.0) {
        float t = d1 / (d1 - d0);
        p1 = mix(p1, p0, t);
        c1 = mix(c1, c0, t);
    }
    vec2 halfViewport = 0.5 * uViewportSize;
    vec2 s0 = p0.xy / p0.w * halfViewport;  // pixels from the viewport's centre
    vec2 s1 = p1.xy / p1.w * halfViewport;
    vec2 along = s1 - s0;
    float segmentLength = length(along);
    along = segmentLength > 1e-6 ? along / segmentLength : vec2(1.0, 0.0);
    vec2 across = vec2(-along.y, along.x);
    // Half a width across and along, back from pixels to NDC, then to clip (× w).
    vec2 acrossNdc = across * (0.5 * uWidthPixels) / halfViewport;
    vec2 alongNdc = along * (0.5 * uWidthPixels) / halfViewport;

    gColor = c0;
    gl_Position = vec4(p0.xy + (-alongNdc + acrossNdc) * p0.w, p0.zw);
    EmitVertex();
    gl_Position = vec4(p0.xy + (-alongNdc - acrossNdc) * p0.w, p0.zw);
    EmitVertex();
    gColor = c1;
    gl_Position = vec4(p1.xy + (alongNdc + acrossNdc) * p1.w, p1.zw);
    EmitVertex();
    gl_Position = vec4(p1.xy + (alongNdc - acrossNdc) * p1.w, p1.zw);
    EmitVertex();
    EndPrimitive();
}
