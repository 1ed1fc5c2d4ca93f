<?xml version="1.0"?>
<!-- invalid model: a declaration and a comment, no element -->
