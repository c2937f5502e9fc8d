// FlowVolumes, growing smoke (LinearAlpha and ExpTexture, substituted at
// //FV::GrowthClip): shortens the ray segment from parameter s0 (release
// time T0 there) to s1 (time T1) to its part where the time, linear along
// it, is <= growthTime: exact for the tet's linear time. False when nothing
// is left. growthTime is declared by the including shader.
bool fvGrowthClip(float T0, float T1, inout float s0, inout float s1)
{
  bool in0 = T0 <= growthTime, in1 = T1 <= growthTime;
  if (in0 && in1)
  {
    return true;
  }
  if (!in0 && !in1)
  {
    return false;
  }
  // T0 and T1 on either side of growthTime: 0 <= f <= 1.
  float sc = s0 + (growthTime - T0) / (T1 - T0) * (s1 - s0);
  if (in0)
  {
    s1 = sc;
  }
  else
  {
    s0 = sc;
  }
  return true;
}
