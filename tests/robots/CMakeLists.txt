# tests for robots are added here
