#include "Shaders.h"

namespace dec::viewer::shaders {

const char* const surfaceVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in float aScalar;
layout(location = 3) in vec2 aTexcoord;
uniform mat4 uModelView;
uniform mat4 uProjection;
out vec3 vViewPosition;
out vec3 vNormal;
out float vScalar;
out vec2 vTexcoord;
void main()
{
    vec4 p = uModelView * vec4(aPosition, 1.0);
    vViewPosition = p.xyz;
    vNormal = mat3(uModelView) * aNormal;
    vScalar = aScalar;
    vTexcoord = aTexcoord;
    gl_Position = uProjection * p;
}
)";

const char* const surfaceFragment = R"(#version 330 core
in vec3 vViewPosition;
in vec3 vNormal;
in float vScalar;
in vec2 vTexcoord;
uniform int uColoring;  // 0 uniform, 1 scalar through the colormap, 2 checkerboard
uniform vec3 uColor;
uniform vec3 uBackColor;
uniform sampler2D uColormap;
uniform vec2 uRange;
uniform int uIsolines;
uniform float uCheckerSize;
uniform int uFlat;
uniform int uLit;
out vec4 fragColor;

vec3 baseColor()
{
    if (uColoring == 1) {
        if (isnan(vScalar)) return vec3(1.0, 0.0, 1.0);
        float t = uRange.y > uRange.x ? (vScalar - uRange.x) / (uRange.y - uRange.x) : 0.5;
        vec3 c = texture(uColormap, vec2(clamp(t, 0.0, 1.0) * (255.0 / 256.0) + 0.5 / 256.0, 0.5)).rgb;
        if (uIsolines > 0) {
            float s = t * float(uIsolines);
            float distance = abs(fract(s + 0.5) - 0.5) / max(fwidth(s), 1e-6);
            c *= mix(0.45, 1.0, clamp(distance - 0.5, 0.0, 1.0));
        }
        return c;
    }
    if (uColoring == 2) {
        vec2 square = floor(vTexcoord / uCheckerSize);
        return mod(square.x + square.y, 2.0) < 0.5 ? vec3(0.93, 0.50, 0.18) : vec3(0.97, 0.97, 0.95);
    }
    return gl_FrontFacing ? uColor : uBackColor;
}

void main()
{
    vec3 n;
    if (uFlat == 1) {
        n = normalize(cross(dFdx(vViewPosition), dFdy(vViewPosition)));
        if (dot(n, vViewPosition) > 0.0) n = -n;
    } else {
        n = normalize(vNormal);
        if (!gl_FrontFacing) n = -n;  // the back side of an open surface
    }
    vec3 color = baseColor();
    if (uLit == 1) {
        vec3 toEye = normalize(-vViewPosition);
        vec3 key = normalize(vec3(0.35, 0.55, 1.0));
        vec3 fill = normalize(vec3(-0.7, -0.25, 0.6));
        float diffuse = 0.20 + 0.65 * max(dot(n, key), 0.0) + 0.25 * max(dot(n, fill), 0.0);
        float specular = 0.22 * pow(max(dot(n, normalize(key + toEye)), 0.0), 40.0);
        color = color * diffuse + vec3(specular);
    }
    fragColor = vec4(color, 1.0);
}
)";

const char* const edgeVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
uniform mat4 uModelView;
uniform mat4 uProjection;
void main() { gl_Position = uProjection * uModelView * vec4(aPosition, 1.0); }
)";

const char* const edgeFragment = R"(#version 330 core
uniform vec3 uColor;
out vec4 fragColor;
void main() { fragColor = vec4(uColor, 1.0); }
)";

const char* const lineVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aColor;
uniform mat4 uModelView;
uniform mat4 uProjection;
out vec3 gColor;
void main()
{
    gColor = aColor;
    gl_Position = uProjection * uModelView * vec4(aPosition, 1.0);
}
)";

const char* const lineGeometry = R"(#version 330 core
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;
in vec3 gColor[];
uniform vec2 uViewport;
uniform float uWidth;
uniform float uDepthBias;
out vec3 fColor;
void main()
{
    vec4 a = gl_in[0].gl_Position;
    vec4 b = gl_in[1].gl_Position;
    if (a.w <= 0.0 || b.w <= 0.0) return;  // a segment reaching behind the eye is left out
    vec2 halfViewport = 0.5 * uViewport;
    vec2 direction = b.xy / b.w * halfViewport - a.xy / a.w * halfViewport;
    float pixels = length(direction);
    direction = pixels > 1e-6 ? direction / pixels : vec2(1.0, 0.0);
    vec2 offset = vec2(-direction.y, direction.x) * (0.5 * uWidth) / halfViewport;
    vec2 extend = direction * (0.5 * uWidth) / halfViewport;  // square caps close the joints
    a.z -= uDepthBias * a.w;
    b.z -= uDepthBias * b.w;
    fColor = gColor[0];
    gl_Position = a + vec4((offset - extend) * a.w, 0.0, 0.0); EmitVertex();
    gl_Position = a + vec4((-offset - extend) * a.w, 0.0, 0.0); EmitVertex();
    fColor = gColor[1];
    gl_Position = b + vec4((offset + extend) * b.w, 0.0, 0.0); EmitVertex();
    gl_Position = b + vec4((-offset + extend) * b.w, 0.0, 0.0); EmitVertex();
    EndPrimitive();
}
)";

const char* const lineFragment = R"(#version 330 core
in vec3 fColor;
out vec4 fragColor;
void main() { fragColor = vec4(fColor, 1.0); }
)";

const char* const markerVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aColor;
uniform mat4 uModelView;
uniform mat4 uProjection;
uniform float uSize;
uniform float uLift;
out vec3 vColor;
void main()
{
    vColor = aColor;
    vec4 p = uModelView * vec4(aPosition, 1.0);
    p.z += uLift;  // towards the eye, so the dot is not cut by the surface it sits on
    gl_Position = uProjection * p;
    gl_PointSize = uSize;
}
)";

const char* const markerFragment = R"(#version 330 core
in vec3 vColor;
out vec4 fragColor;
void main()
{
    vec2 p = 2.0 * gl_PointCoord - 1.0;
    float r = dot(p, p);
    if (r > 1.0) discard;
    fragColor = vec4(r > 0.55 ? 0.45 * vColor : vColor, 1.0);
}
)";

const char* const overlayVertex = R"(#version 330 core
layout(location = 0) in vec2 aPixel;
layout(location = 1) in vec2 aTexcoord;
layout(location = 2) in vec4 aColor;
uniform vec2 uViewport;
out vec2 vTexcoord;
out vec4 vColor;
void main()
{
    vTexcoord = aTexcoord;
    vColor = aColor;
    gl_Position = vec4(2.0 * aPixel.x / uViewport.x - 1.0, 1.0 - 2.0 * aPixel.y / uViewport.y, 0.0, 1.0);
}
)";

const char* const overlayFragment = R"(#version 330 core
in vec2 vTexcoord;
in vec4 vColor;
uniform sampler2D uFont;
out vec4 fragColor;
void main()
{
    float coverage = vTexcoord.x < 0.0 ? 1.0 : texture(uFont, vTexcoord).r;  // x < 0: a plain rectangle
    fragColor = vec4(vColor.rgb, vColor.a * coverage);
}
)";

}  // namespace dec::viewer::shaders
