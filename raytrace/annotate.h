#pragma once
// Internal: an AnnotationLayout drawn with Cairo in the image's pixel units — on the PNG's
// pixels, or on a PDF or SVG page scaled to them — labels with halos, leader lines, mark dots
// and the legend, all as vector paths and text.
#include <cairo.h>

#include "screwmesh/raytrace/annotation.h"
#include "screwmesh/raytrace/image.h"

namespace screwmesh::raytrace {

// Draws the layout on cr, whose user units are the image's pixels.
void draw_annotations(cairo_t* cr, const AnnotationLayout& layout);

// The image with the layout drawn on it (the PNG's picture); the image unchanged when the
// layout draws nothing.
Image annotated(const Image& image, const AnnotationLayout& layout);

// A Cairo image surface (ARGB32, premultiplied) of the image, and the image of one.
cairo_surface_t* to_cairo(const Image& image);
Image from_cairo(cairo_surface_t* surface, bool has_alpha);

}  // namespace screwmesh::raytrace
