# tests for planner are added here
