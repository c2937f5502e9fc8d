//VTK::System::Dec
//FV::Defines
// FlowVolumes, LinearAlpha mode: per-view classification of one
// tetrahedron on the GPU. Finds the Shirley-Tuchman thick vertex (the
// thickest ray through a projected vertex or a crossing of two projected
// edges) and emits the tet's back faces, which cover its projection exactly
// once (also with the camera inside it), with the four face planes flat.
layout(lines_adjacency) in;
layout(triangle_strip, max_vertices = 12) out;

in vec4 vertexVCVSOutput[];
//FV::Tau

uniform mat4 VCDC;
uniform mat4 DCVC;
uniform int parallelProjection;

flat out vec4 plane0;
flat out vec4 plane1;
flat out vec4 plane2;
flat out vec4 plane3;
flat out float tauCell;
flat out float lmaxCell;
#ifdef FV_GROWTH
flat out vec4 timePlaneCell; // the tet's release time, linear in model coordinates
#endif

vec4 P[4];

//FV::RayInTet

// Length of the part of the ray o + t dir (t >= 0) inside the tetrahedron.
float thickness(vec3 o, vec3 dir)
{
  float tin, tout;
  return fvRayInTet(P, o, dir, tin, tout) ? max(0.0, tout - tin) : 0.0;
}

float thicknessAt(vec2 ndc)
{
  vec4 a = DCVC * vec4(ndc, -1.0, 1.0);
  vec4 b = DCVC * vec4(ndc, 1.0, 1.0);
  a /= a.w;
  b /= b.w;
  return thickness(a.xyz, normalize(b.xyz - a.xyz));
}

void main()
{
  vec3 v[4];
  for (int i = 0; i < 4; ++i)
  {
    v[i] = vertexVCVSOutput[i].xyz / vertexVCVSOutput[i].w;
  }
  float t = fvTauOf(gl_PrimitiveIDIn);
  if (!(t > 0.0))
  {
    return;
  }
  // Face k is opposite vertex k; outward unit normals.
  float l2 = 0.0;
  for (int i = 0; i < 4; ++i)
  {
    for (int j = i + 1; j < 4; ++j)
    {
      vec3 e = v[j] - v[i];
      l2 = max(l2, dot(e, e));
    }
  }
  float vol6 = dot(cross(v[1] - v[0], v[2] - v[0]), v[3] - v[0]);
  if (!(abs(vol6) > 1.0e-12 * l2 * sqrt(l2)))
  {
    return; // degenerate
  }
  int F[12] = int[12](1, 2, 3, 0, 3, 2, 0, 1, 3, 0, 2, 1);
  for (int k = 0; k < 4; ++k)
  {
    vec3 a = v[F[3 * k]];
    vec3 n = normalize(cross(v[F[3 * k + 1]] - a, v[F[3 * k + 2]] - a));
    if (dot(n, v[k] - a) > 0.0)
    {
      n = -n;
    }
    P[k] = vec4(n, dot(n, a));
  }
  float lmax = 0.0;
  {
    // The thick vertex of Shirley-Tuchman: the thickest ray through a
    // projected vertex or through the crossing of two projected edges.
    vec2 q[4];
    bool ok = true;
    for (int i = 0; i < 4; ++i)
    {
      vec4 c = VCDC * vec4(v[i], 1.0);
      ok = ok && c.w > 0.0;
      q[i] = c.xy / c.w;
    }
    if (ok)
    {
      for (int i = 0; i < 4; ++i)
      {
        lmax = max(lmax, thicknessAt(q[i]));
      }
      int E[12] = int[12](0, 1, 2, 3, 0, 2, 1, 3, 0, 3, 1, 2);
      for (int k = 0; k < 3; ++k)
      {
        vec2 p0 = q[E[4 * k]], p1 = q[E[4 * k + 1]], r0 = q[E[4 * k + 2]], r1 = q[E[4 * k + 3]];
        vec2 d0 = p1 - p0, d1 = r1 - r0;
        float den = d0.x * d1.y - d0.y * d1.x;
        if (abs(den) > 0.0)
        {
          vec2 w = r0 - p0;
          float s = (w.x * d1.y - w.y * d1.x) / den;
          float u = (w.x * d0.y - w.y * d0.x) / den;
          if (s >= 0.0 && s <= 1.0 && u >= 0.0 && u <= 1.0)
          {
            lmax = max(lmax, thicknessAt(p0 + s * d0));
          }
        }
      }
    }
  }
  for (int k = 0; k < 4; ++k)
  {
    vec3 a = v[F[3 * k]];
    bool back = parallelProjection == 1 ? P[k].z < 0.0 : dot(P[k].xyz, a) > 0.0;
    if (!back)
    {
      continue;
    }
    for (int j = 0; j < 3; ++j)
    {
      plane0 = P[0];
      plane1 = P[1];
      plane2 = P[2];
      plane3 = P[3];
      tauCell = t;
      lmaxCell = lmax;
#ifdef FV_GROWTH
      timePlaneCell = fvTimePlane(gl_PrimitiveIDIn);
#endif
      gl_Position = VCDC * vec4(v[F[3 * k + j]], 1.0);
      EmitVertex();
    }
    EndPrimitive();
  }
}
