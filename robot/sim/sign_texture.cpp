#include "robot/sim/sign_texture.hpp"

#include <vtkNew.h>
#include <vtkStdString.h>
#include <vtkTextProperty.h>
#include <vtkTextRenderer.h>

#include <algorithm>
#include <array>
#include <string>

namespace sitewalk::robot::sim {

namespace {

using Rgb = std::array<unsigned char, 3>;

void fill(vtkImageData* img, int x0, int y0, int x1, int y1, Rgb c) {
    int dims[3];
    img->GetDimensions(dims);
    for (int y = std::max(0, y0); y < std::min(dims[1], y1); ++y)
        for (int x = std::max(0, x0); x < std::min(dims[0], x1); ++x) {
            auto* p = static_cast<unsigned char*>(img->GetScalarPointer(x, y, 0));
            p[0] = c[0];
            p[1] = c[1];
            p[2] = c[2];
        }
}

// Draws `text` centred in the box [x0, x1] x [y0, y1] (image rows count up), as large as fits.
void drawText(vtkImageData* img, const std::string& text, int x0, int y0, int x1, int y1, Rgb color, bool bold) {
    vtkTextRenderer* tr = vtkTextRenderer::GetInstance();
    if (!tr || text.empty()) return;
    vtkNew<vtkTextProperty> prop;
    prop->SetFontFamilyToArial();
    prop->SetBold(bold);
    prop->SetColor(color[0] / 255.0, color[1] / 255.0, color[2] / 255.0);
    prop->SetBackgroundOpacity(0.0);
    vtkNew<vtkImageData> glyphs;
    int size = std::max(8, int((y1 - y0) * 0.8));
    int dims[2] = {0, 0};
    for (int tries = 0; tries < 12; ++tries) {
        prop->SetFontSize(size);
        if (!tr->RenderString(prop, vtkStdString(text), glyphs, dims, 72)) return;
        if (dims[0] <= (x1 - x0) * 0.94 && dims[1] <= (y1 - y0)) break;
        size = int(size * 0.85);
    }
    int gext[6];
    glyphs->GetExtent(gext);
    const int ox = x0 + ((x1 - x0) - dims[0]) / 2, oy = y0 + ((y1 - y0) - dims[1]) / 2;
    int idims[3];
    img->GetDimensions(idims);
    const int comps = glyphs->GetNumberOfScalarComponents();
    for (int y = 0; y < dims[1] && y <= gext[3] - gext[2]; ++y)
        for (int x = 0; x < dims[0] && x <= gext[1] - gext[0]; ++x) {
            const int tx = ox + x, ty = oy + y;
            if (tx < 0 || ty < 0 || tx >= idims[0] || ty >= idims[1]) continue;
            const auto* g = static_cast<unsigned char*>(glyphs->GetScalarPointer(gext[0] + x, gext[2] + y, 0));
            const double a = comps == 4 ? g[3] / 255.0 : 1.0;
            if (a <= 0) continue;
            auto* p = static_cast<unsigned char*>(img->GetScalarPointer(tx, ty, 0));
            for (int k = 0; k < 3; ++k) p[k] = static_cast<unsigned char>(p[k] * (1 - a) + g[std::min(k, comps - 1)] * a);
        }
}

}  // namespace

vtkSmartPointer<vtkImageData> renderSignImage(const PrintedFace& face, int W) {
    const double aspect = face.v.norm() / std::max(1e-6, face.u.norm());
    const int H = std::max(32, int(W * aspect));
    auto img = vtkSmartPointer<vtkImageData>::New();
    img->SetDimensions(W, H, 1);
    img->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
    const Rgb white{250, 250, 250}, black{15, 15, 15};
    fill(img, 0, 0, W, H, black);
    const int b = std::max(3, W / 60);
    fill(img, b, b, W - b, H - b, white);
    Rgb band = {255, 205, 0}, band_text = black;
    if (face.style == "danger") band = {200, 16, 46}, band_text = white;
    if (face.style == "notice") band = {0, 82, 160}, band_text = white;
    int body_top = H - b;
    if (!face.header.empty()) {
        const int band_h = int(H * 0.3);
        fill(img, b, H - b - band_h, W - b, H - b, band);
        drawText(img, face.header, b * 2, H - b - band_h, W - b * 2, H - b, band_text, true);
        body_top = H - b - band_h;
    }
    const int n = static_cast<int>(face.lines.size());
    const int line_h = n > 0 ? (body_top - b) / n : 0;
    for (int i = 0; i < n; ++i) {
        const int y1 = body_top - i * line_h - line_h / 10, y0 = body_top - (i + 1) * line_h + line_h / 10;
        drawText(img, face.lines[std::size_t(i)], b * 2, y0, W - b * 2, y1, black, true);
    }
    return img;
}

}  // namespace sitewalk::robot::sim
