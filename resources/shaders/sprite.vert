#version 330 core
// Six vertices per particle (two triangles of its quad), placed exactly as render::SplatRenderer
// places its sprites. The particle comes from the buffer texture uSprites by gl_VertexID: texel
// 2 i holds x, y, z (scene units, y up) and radius (scene units), texel 2 i + 1 the linear straight
// rgba, i = uFirst + gl_VertexID / 6.
// The view rotation and target take a particle to camera space v (x right, y up, z toward the eye).
// Orthographic: pixel offset from the view centre = v.xy * pixelsPerUnit. Perspective: the eye is
// uDistance from the target, depth = uDistance - v.z, scale = uFocalPx / depth (particles closer than
// uNear are not drawn). Radius R = max(size * scale * mult, minRadiusPx), drawn out to R + 0.5 pixels.
uniform samplerBuffer uSprites;
uniform int uFirst;           // the frame's first sprite in uSprites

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

// The quad's corners in [-1, 1]^2, two counter-clockwise triangles.
const vec2 kCorners[6] = vec2[6](vec2(-1.0, -1.0), vec2(1.0, -1.0), vec2(-1.0, 1.0),
                                 vec2(-1.0, 1.0), vec2(1.0, -1.0), vec2(1.0, 1.0));

void main()
{
    int sprite = uFirst + gl_VertexID / 6;
    vec2 corner = kCorners[gl_VertexID % 6];
    vec4 posSize = texelFetch(uSprites, 2 * sprite);
    vec4 color = texelFetch(uSprites, 2 * sprite + 1);
    vec3 v = (posSize.xyz - uTarget) * uRotation; // row vector times matrix: the dot with each axis
    float scale = uPixelsPerUnit;
    if (uPerspective) {
        float depth = uDistance - v.z;
        if (depth <= uNear) {
            gl_Position = vec4(0.0, 0.0, 2.0, 1.0); // outside the clip volume: culled
            return;
        }
        scale = uFocalPx / depth;
    }
    float radius = max(abs(posSize.w) * scale * uSizeMultiplier, uMinRadiusPx);
    float extent = radius + 0.5;
    vec2 centerPx = v.xy * scale;                        // y up, relative to the view centre
    vec2 cornerPx = centerPx + corner * (extent + 1.0); // +1: cover every touched pixel centre
    gl_Position = vec4(cornerPx * 2.0 / uViewportPx, 0.0, 1.0);
    vLocalPx = corner * (extent + 1.0);
    vExtent = extent;
    vInvFade = 1.0 / (uSoftness * radius + 1.0);
    vColor = color;
}
