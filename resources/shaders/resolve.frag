#version 330 core
// Composites the linear premultiplied particle layer over the background and encodes sRGB, the
// same arithmetic as SplatRenderer::resolveBand, so the viewport shows the exported frame.
in vec2 vUv;

uniform sampler2D uLayer;
uniform vec4 uBackground; // linear, straight alpha

out vec4 fragColor;

vec3 linearToSrgb(vec3 c)
{
    c = clamp(c, 0.0, 1.0);
    vec3 lo = c * 12.92;
    vec3 hi = 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055;
    return mix(lo, hi, step(vec3(0.0031308), c));
}

void main()
{
    vec4 layer = texture(uLayer, vUv);
    float layerA = min(layer.a, 1.0);
    float keep = 1.0 - layerA;
    vec3 rgb = layer.rgb + uBackground.rgb * uBackground.a * keep;
    // The viewport is always opaque: a transparent background is shown as its colour.
    fragColor = vec4(linearToSrgb(rgb), 1.0);
}
