#version 330 core
// One instanced quad per particle, placed exactly as render::SplatRenderer places its sprites:
// pixel = (p - centre) * pixelsPerUnit + size / 2 (y flipped), radius R = max(size * ppu * mult,
// minRadiusPx), drawn out to the extent R + 0.5 pixels.
layout(location = 0) in vec2 aCorner;   // unit quad corner in [-1, 1]^2
layout(location = 1) in vec3 aPosSize;  // particle x, y (scene units, y up) and radius (scene units)
layout(location = 2) in vec4 aColor;    // linear straight rgba

uniform vec2 uCenter;         // scene point at the middle of the view
uniform vec2 uViewportPx;     // framebuffer size in pixels
uniform float uPixelsPerUnit; // framebuffer pixels per scene unit
uniform float uSizeMultiplier;
uniform float uMinRadiusPx;

out vec2 vLocalPx; // offset from the sprite centre, pixels
flat out float vExtent;
flat out float vInvFade;
flat out vec4 vColor;

uniform float uSoftness;

void main()
{
    float radius = max(abs(aPosSize.z) * uPixelsPerUnit * uSizeMultiplier, uMinRadiusPx);
    float extent = radius + 0.5;
    vec2 centerPx = (aPosSize.xy - uCenter) * uPixelsPerUnit; // y up, relative to the view centre
    vec2 cornerPx = centerPx + aCorner * (extent + 1.0);     // +1: cover every touched pixel centre
    gl_Position = vec4(cornerPx * 2.0 / uViewportPx, 0.0, 1.0);
    vLocalPx = aCorner * (extent + 1.0);
    vExtent = extent;
    vInvFade = 1.0 / (uSoftness * radius + 1.0);
    vColor = aColor;
}
