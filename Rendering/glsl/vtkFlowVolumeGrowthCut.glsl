// FlowVolumes, Exact mode with growing smoke (substituted at
// //FV::GrowthCut): the point of the edge from vb (time - growthTime = sb
// <= 0) to va (sa > 0) where the time crosses growthTime. The jump faces
// (vtkFlowVolumeJumpGS) and the fronts (vtkFlowVolumeFrontGS) call it with
// the same vertices in the same order, so a clipped face and the front it
// meets share their edge bit for bit, and rasterize watertight: each ray
// that enters the drawn part of a tet leaves it through one of them.
vec3 fvCut(vec3 vb, float sb, vec3 va, float sa)
{
  return vb + (sb / (sb - sa)) * (va - vb);
}
