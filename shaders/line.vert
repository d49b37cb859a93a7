#version 330 core
// line: the grid, the cube's edges, the ghosts and the trail as wide lines. Each segment
// p0p1 is a quad of 4 corners (render/geometry.h, WideLineVertex): every corner projects both
// ends and moves uWidthPixels/2 across the segment and uWidthPixels/2 past its own end on
// screen (square caps, which close the joints of a polyline). Core profile has no wide lines.

layout(location = 0) in vec3 aPosition;    // this end, object (or world) coordinates
layout(location = 1) in vec3 aOtherEnd;    // the segment's other end
layout(location = 2) in vec4 aColor;       // this end's RGBA, alpha blended
layout(location = 3) in vec4 aOtherColor;  // the other end's
layout(location = 4) in vec2 aCorner;      // (along, across): along −1 at p0, +1 at p1

uniform mat4 uModelViewProjection;  // P V M
uniform vec2 uViewportSize;         // pixels
uniform float uWidthPixels;

out vec4 vColor;
out vec3 vPosition;  // this corner's end, object coordinates (line.frag's fade)

void main() {
    vec4 p = uModelViewProjection * vec4(aPosition, 1.0);
    vec4 q = uModelViewProjection * vec4(aOtherEnd, 1.0);
    vec4 color = aColor;
    vec3 position = aPosition;
    // Clip against the near plane z = −w first: past it the division by w flips the segment.
    float dp = p.z + p.w;
    float dq = q.z + q.w;
    if (dp < 0.0 && dq < 0.0) {
        gl_Position = vec4(0.0, 0.0, 2.0, 1.0);  // the whole quad beyond the far plane: culled
        vColor = color;
        vPosition = aPosition;
        return;
    }
    if (dp < 0.0) {
        float t = dp / (dp - dq);
        p = mix(p, q, t);
        color = mix(aColor, aOtherColor, t);
        position = mix(aPosition, aOtherEnd, t);
    } else if (dq < 0.0) {
        float t = dq / (dq - dp);
        q = mix(q, p, t);
    }
    vec2 halfViewport = 0.5 * uViewportSize;
    vec2 sp = p.xy / p.w * halfViewport;  // pixels from the viewport's centre
    vec2 sq = q.xy / q.w * halfViewport;
    vec2 along = aCorner.x < 0.0 ? sq - sp : sp - sq;  // p0 → p1, from either end
    float segmentLength = length(along);
    along = segmentLength > 1e-6 ? along / segmentLength : vec2(1.0, 0.0);
    vec2 across = vec2(-along.y, along.x);
    // Half a width along and across, back from pixels to NDC, then to clip (× w).
    vec2 offsetNdc = (aCorner.x * along + aCorner.y * across) * (0.5 * uWidthPixels) / halfViewport;
    vColor = color;
    vPosition = position;
    gl_Position = vec4(p.xy + offsetNdc * p.w, p.zw);
}
