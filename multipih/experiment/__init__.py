"""multipih.experiment."""
