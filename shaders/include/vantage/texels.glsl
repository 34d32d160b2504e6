// A mat4 stored as 4 consecutive texels (its columns) of a float texel buffer, from `first`.
mat4 texelMatrix(samplerBuffer texels, int first) {
  return mat4(texelFetch(texels, first), texelFetch(texels, first + 1), texelFetch(texels, first + 2),
              texelFetch(texels, first + 3));
}
