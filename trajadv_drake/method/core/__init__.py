"""The method's core: psi and its laws, the classifier, the reference path, the settings."""
