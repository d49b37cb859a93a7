# tests/ui: owned by the ui work
