"""Pictures: buildings, floors side by side, and the paths of navigation methods (matplotlib, lazily)."""
