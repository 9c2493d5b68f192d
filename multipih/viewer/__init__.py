"""multipih.viewer."""
