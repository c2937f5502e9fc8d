// FlowVolumes: the part [tin, tout] of the ray o + t dir (t >= 0) inside a
// tetrahedron given by its four face planes P (inside: dot(n, x) <= w).
// Shared by the LinearAlpha shaders, substituted at //FV::RayInTet.
// False when the ray runs parallel to a face and outside it; tout < tin
// when it misses the tetrahedron otherwise.
bool fvRayInTet(vec4 P[4], vec3 o, vec3 dir, out float tin, out float tout)
{
  tin = 0.0;
  tout = 3.0e38;
  for (int k = 0; k < 4; ++k)
  {
    float denom = dot(P[k].xyz, dir);
    float num = P[k].w - dot(P[k].xyz, o);
    if (denom > 0.0)
    {
      tout = min(tout, num / denom);
    }
    else if (denom < 0.0)
    {
      tin = max(tin, num / denom);
    }
    else if (num < 0.0)
    {
      return false;
    }
  }
  return true;
}
