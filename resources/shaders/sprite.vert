#version 330 core
// One instanced quad per particle, placed exactly as render::SplatRenderer places its sprites.
// The view rotation and target take a particle to camera space v (x right, y up, z toward the eye).
// Orthographic: pixel offset from the view centre = v.xy * pixelsPerUnit. Perspective: the eye is
// uDistance from the target, depth = uDistance - v.z, scale = uFocalPx / depth (particles closer than
// uNear are not drawn). Radius R = max(size * scale * mult, minRadiusPx), drawn out to R + 0.5 pixels.
layout(location = 0) in vec2 aCorner;   // unit quad corner in [-1, 1]^2
layout(location = 1) in vec4 aPosSize;  // particle x, y, z (scene units, y up) and radius (scene units)
layout(location = 2) in vec4 aColor;    // linear straight rgba

uniform mat3 uRotation;       // columns: the camera's right, up and back axes in scene space
uniform vec3 uTarget;         // scene point at the middle of the view
uniform vec2 uViewportPx;     // framebuffer size in pixels
uniform float uPixelsPerUnit; // orthographic: framebuffer pixels per scene unit
uniform bool uPerspective;
uniform float uDistance;      // perspective: eye to target, scene units
uniform float uFocalPx;       // perspective: pixels per scene unit at depth 1
uniform float uNear;          // perspective: nearest drawn depth
uniform float uSizeMultiplier;
uniform float uMinRadiusPx;

out vec2 vLocalPx; // offset from the sprite centre, pixels
flat out float vExtent;
flat out float vInvFade;
flat out vec4 vColor;

uniform float uSoftness;

void main()
{
    vec3 v = (aPosSize.xyz - uTarget) * uRotation; // row vector times matrix: the dot with each axis
    float scale = uPixelsPerUnit;
    if (uPerspective) {
        float depth = uDistance - v.z;
        if (depth <= uNear) {
            gl_Position = vec4(0.0, 0.0, 2.0, 1.0); // outside the clip volume: culled
            return;
        }
        scale = uFocalPx / depth;
    }
    float radius = max(abs(aPosSize.w) * scale * uSizeMultiplier, uMinRadiusPx);
    float extent = radius + 0.5;
    vec2 centerPx = v.xy * scale;                         // y up, relative to the view centre
    vec2 cornerPx = centerPx + aCorner * (extent + 1.0); // +1: cover every touched pixel centre
    gl_Position = vec4(cornerPx * 2.0 / uViewportPx, 0.0, 1.0);
    vLocalPx = aCorner * (extent + 1.0);
    vExtent = extent;
    vInvFade = 1.0 / (uSoftness * radius + 1.0);
    vColor = aColor;
}
