# tests for cli are added here
