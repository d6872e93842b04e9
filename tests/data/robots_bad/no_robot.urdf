<?xml version="1.0"?>
<robut name="x"></robut>
