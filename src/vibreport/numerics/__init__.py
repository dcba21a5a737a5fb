"""Generic numerical methods, independent of any one study."""
