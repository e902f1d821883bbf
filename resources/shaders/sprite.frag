#version 330 core
// The CPU renderer's sprite profile: t = clamp((R + 0.5 - d) / (softness R + 1), 0, 1),
// w = t^2 (3 - 2t) * alpha, d in pixels from the sprite centre to the pixel centre. Output is
// premultiplied linear colour; the blend state makes it additive (smoke) or "over" (solid).
in vec2 vLocalPx;
flat in float vExtent;
flat in float vInvFade;
flat in vec4 vColor;

uniform float uExposure;

out vec4 fragColor;

void main()
{
    float d = length(vLocalPx);
    float t = clamp((vExtent - d) * vInvFade, 0.0, 1.0);
    float w = t * t * (3.0 - 2.0 * t) * clamp(vColor.a, 0.0, 1.0);
    if (w <= 0.0)
        discard;
    fragColor = vec4(clamp(vColor.rgb, 0.0, 1.0) * uExposure * w, w);
}
