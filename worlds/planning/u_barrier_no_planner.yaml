# The U barrier without a planner: line of sight to the goal drives into the pocket and the
# hull into its bottom (the collision this twin expects).
include: u_barrier.base.yaml
expect:
  min_collisions: 1
