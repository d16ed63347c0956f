# tests for bench are added here
